#include "explain.hpp"

#include <cmath>
#include <cstdio>
#include <string>

namespace sistr::diagnose {
namespace {

std::string F(const char* format, double v) {
    char text[64];
    std::snprintf(text, sizeof(text), format, v);
    return text;
}

std::string Improvement(const DiagnosedEffect& e, const ModelFit& before, bool gantry) {
    const ChannelFit& b = gantry ? before.gantry : before.scans;
    const ChannelFit& a = gantry ? e.after.gantry : e.after.scans;
    return std::string("; likelihood per ") + (gantry ? "encoder sample" : "range") +
           " improved from " + F("%.2f", -b.nll_per_sample) + " to " +
           F("%.2f", -a.nll_per_sample) + " (log density), rms " + F("%.4f", b.rms_m) + " -> " +
           F("%.4f", a.rms_m) + " m";
}

std::string Span(const DiagnosisRegion* r) {
    if (r == nullptr) return "Throughout the recording";
    return "Between " + F("%.1f", r->t0) + " s and " + F("%.1f", r->t1) + " s";
}

// Spec 6.1: what a lab could check when the misfit depends on the variable.
std::string LabCheck(ResidualVariable v) {
    switch (v) {
        case ResidualVariable::kRangeM:
            return "the range calibration at several distances (a target moved through the range)";
        case ResidualVariable::kBeam:
            return "the scanner's angular encoder and mirror (a flat target across the beams)";
        case ResidualVariable::kTimeS:
            return "warm-up and vibration over the run (a still target logged from power-on)";
        case ResidualVariable::kSpeedMps:
            return "vibration and the scan-to-encoder timing at speed (runs at several speeds)";
        case ResidualVariable::kX:
        case ResidualVariable::kY:
        case ResidualVariable::kZ:
            return "the straightness and squareness of the gantry's " +
                   std::string(VariableName(v)) + " rail (a laser tracker or a straight-edge)";
        case ResidualVariable::kRoll:
        case ResidualVariable::kPitch:
        case ResidualVariable::kYaw:
            return "the gantry's " + std::string(VariableName(v)) +
                   " axis calibration and the mount's rigidity";
        case ResidualVariable::kIncidenceDeg:
            return "the unit's response on oblique surfaces (a target turned through angles)";
    }
    return "";
}

// One sentence per parameter struct.
struct Sentence {
    const DiagnosedEffect& e;
    const ModelFit& before;
    const DiagnosisRegion* region;

    std::string Scans() const { return Improvement(e, before, false) + "."; }
    std::string Gantry() const { return Improvement(e, before, true) + "."; }

    std::string operator()(const ObscurantParams& p) const {
        return "Between " + F("%.1f", p.t0) + " s and " + F("%.1f", p.t1) + " s, beams " +
               F("%.0f", p.beam0) + "-" + F("%.0f", p.beam1) +
               " read short or not at all where the scene has surfaces: smoke backscatter and "
               "attenuation the nominal model leaves out; fitted visibility " +
               F("%.3g", p.visibility_m) + " m" + Scans();
    }
    std::string operator()(const DownwashClearingParams& p) const {
        return "Inside the smoke, the beams within " + F("%.1f", p.half_angle_deg) +
               " deg of the middle beam see the surfaces as in clear air: the rotor's downwash "
               "clears a sector beneath the sensor" +
               Scans();
    }
    std::string operator()(const RangeBiasParams& p) const {
        return Span(region) + ", ranges read " + F("%+.1f", 100 * p.bias_m) +
               " cm from the true distance: a constant range offset the nominal model leaves out "
               "(calibration)" +
               Scans();
    }
    std::string operator()(const RangeScaleParams& p) const {
        return Span(region) + ", ranges read " + F("%+.2f", 100 * p.scale) +
               " % of the distance long: a range scale error (clock or calibration) the nominal "
               "model leaves out" +
               Scans();
    }
    std::string operator()(const WarmupDriftParams& p) const {
        return "Ranges start " + F("%+.1f", 100 * p.amplitude_m) +
               " cm off and settle with a time constant of " + F("%.3g", p.time_constant_s) +
               " s: the sensor warming up, which the nominal model leaves out" + Scans();
    }
    std::string operator()(const NoiseLevelParams& p) const {
        return "The range noise is " + F("%.2f", 100 * p.sd_m) +
               " cm (sd), not the nominal 1.11 cm: a noisier (or quieter) unit or surface" +
               Scans();
    }
    std::string operator()(const MountMisalignmentParams& p) const {
        return "The scanner is mounted turned by roll " + F("%.2f", p.roll * 180 / M_PI) +
               ", pitch " + F("%.2f", p.pitch * 180 / M_PI) + ", yaw " +
               F("%.2f", p.yaw * 180 / M_PI) +
               " deg from what recording.json declares: edges and slopes fall where the declared "
               "mount does not put them" +
               Scans();
    }
    std::string operator()(const PoseLatencyParams& p) const {
        return "Scans are stamped " + F("%.0f", 1000 * p.latency_s) +
               " ms after the moment they were taken: edges are seen where the carriage was that "
               "much earlier" +
               Scans();
    }
    std::string operator()(const MixedPixelsParams& p) const {
        return "At depth edges the readings fall between foreground and background: a beam "
               "footprint of " +
               F("%.1f", 1000 * p.beam_divergence_rad) +
               " mrad straddling the edge (mixed pixels), which the nominal model's thin beams "
               "leave out" +
               Scans();
    }
    std::string operator()(const ServoLagParams& p) const {
        return Span(region) + ", the " + std::string(sistr::AxisName(p.axis)) +
               " encoder trails its setpoint: a first-order servo lag of " +
               F("%.3g", p.time_constant_s) + " s the nominal model leaves out" + Gantry();
    }
    std::string operator()(const VelocityLimitParams& p) const {
        return Span(region) + ", axis " + std::string(sistr::AxisName(p.axis)) +
               " moves no faster than " + F("%.3g", p.v_max) +
               " (m or rad)/s although commanded faster: a speed limit in the drive" + Gantry();
    }
    std::string operator()(const StictionParams& p) const {
        return Span(region) + ", axis " + std::string(sistr::AxisName(p.axis)) +
               " does not follow motion commanded slower than " + F("%.3g", p.v_min) +
               " (m or rad)/s: stiction above the nominal minimum speed" + Gantry();
    }
    std::string operator()(const EmpiricalParams& p) const {
        const std::string v(VariableName(p.variable));
        return "Between " + F("%.1f", p.t0) + " s and " + F("%.1f", p.t1) + " s, beams " +
               F("%.0f", p.beam0) + "-" + F("%.0f", p.beam1) +
               ", the ranges depart by a pattern in " + v + " (" + p.form + ", rms " +
               F("%.1f", 1000 * p.rms_m) + " mm, " + F("%.0f", 100 * p.explained_fraction) +
               " % of the residual variance): a term fitted on " + v +
               ", not a named physical cause; check " + LabCheck(p.variable) + Scans();
    }
};

}  // namespace

std::string Explain(const DiagnosedEffect& e, const ModelFit& before,
                    const DiagnosisRegion* region) {
    return std::visit(Sentence{e, before, region}, e.params);
}

}  // namespace sistr::diagnose
