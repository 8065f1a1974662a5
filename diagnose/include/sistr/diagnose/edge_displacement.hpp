#pragma once
// Which way the readings at depth edges moved, against the beam's angle from the scan's middle:
// the mixed pixels' identifiability test (issue 22 part 1, docs/diagnose.md section 4b).
//
// A beam at a depth edge that reads off the thin beam's range reads toward one of its neighbours'
// surfaces: the one whose range differs from its own in the reading's direction. Call that side
// d = +1 (the next beam's) or -1 (the previous beam's), and w the beam's angle from the middle of
// the fan. Physics tells the causes apart by how d goes with w:
// - a footprint straddling the edge (mixed_pixels) reads between the surfaces: the beam on the
//   near side is pulled toward the far surface and the beam on the far side toward the near one,
//   so the two neighbours of an edge misread toward each other, d = +1 and -1 alike, whichever
//   side of the scan the edge is on: sum d w ~ 0;
// - a scale error of the beam angles (phi_true - phi_0 = (1 + eps)(phi - phi_0)) moves every
//   beam's line of sight by eps w, outward for eps > 0 at both ends of the fan: a beam misreads
//   only on the side it looks toward, d = sign(eps w), so sum d w = sign(eps) sum |w|;
// - a constant angular offset (a mount yaw) or encoder noise moves edges one way, or at random,
//   whatever w is: sum d w ~ 0 over a scene with edges on both sides.
// So the asymmetry A = sum d w / sum |w| lies in [-1, 1]: about 0 for a footprint, near +-1 for
// an angle scale; under d's sign independent of w (the footprint's and the noise's null), sum d w
// has sd sqrt(sum w^2), which `sigmas` divides it by.
// A range offset that moves every reading of a scan alike (a bias, a warm-up drift) displaces no
// edge, but over a scene whose far surfaces lie mostly outward (seen from above, a box's top
// hides the floor beyond its outer side, its inner side is a visible face) it would read as
// misreads toward the far side, so outward: each residual is taken from the scan's median
// residual, which the few beams at edges do not move.
#include <cmath>
#include <span>
#include <vector>

namespace sistr::diagnose {

struct EdgeDisplacement {
    int misread = 0;         // edge beams whose reading went toward one neighbour's surface
    double asymmetry = 0.0;  // A = sum d w / sum |w|, in [-1, 1]; 0 when nothing was misread
    double sigmas = 0.0;     // sum d w / sqrt(sum w^2): A's departure from 0 in its null sd

    // Not a footprint's: |A| at least `max_asymmetry` (in (0, 1]) and `min_sigmas` from 0 (the
    // mixed pixels' gate, with diagnose.identify.mixed_max_edge_asymmetry and
    // .mixed_edge_asymmetry_sigmas).
    bool OneWay(double max_asymmetry, double min_sigmas) const {
        return std::abs(asymmetry) >= max_asymmetry && std::abs(sigmas) >= min_sigmas;
    }
};

class EdgeDisplacementTally {
  public:
    // edge_step_m: the range difference to a neighbour that makes a depth edge (m, > 0);
    // misread_m: how far a reading departs from the thin beam's range to count (m, > 0).
    EdgeDisplacementTally(double edge_step_m, double misread_m);

    // One scan, all three of equal length, beam order: model_m the thin beam's predicted range
    // (m; NaN or inf where no surface is within reach: a beam there is no edge's neighbour),
    // residual_m the reading less the model's mean range (m; NaN where there is none: no return,
    // smoke; taken from the scan's median), beam_offset_deg the beam's nominal angle less the fan's
    // middle (deg).
    void AddScan(std::span<const float> model_m, std::span<const float> residual_m,
                 std::span<const double> beam_offset_deg);

    EdgeDisplacement Result() const;

  private:
    double edge_step_m_ = 0.0, misread_m_ = 0.0;
    int misread_ = 0;
    double sum_dw_ = 0.0, sum_abs_w_ = 0.0, sum_w2_ = 0.0;
    std::vector<float> finite_;  // the scan's residuals, for their median (reused)
};

}  // namespace sistr::diagnose
