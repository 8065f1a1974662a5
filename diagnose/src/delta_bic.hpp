#pragma once
// The change of the Bayesian information criterion an effect brings (spec section 6's
// `delta_bic`): BIC = 2 NLL + k ln n (Schwarz 1978), so adding k parameters that change the
// negative log likelihood by delta_nll changes it by 2 delta_nll + k ln n; negative is better.
// Every place diagnose ranks, accepts or drops an effect computes it here.
namespace sistr::diagnose {

// `log_n`: ln of the number of samples the likelihood is over (scans' readings and encoder values).
inline double DeltaBic(double delta_nll, int parameters, double log_n) {
    return 2 * delta_nll + parameters * log_n;
}

}  // namespace sistr::diagnose
