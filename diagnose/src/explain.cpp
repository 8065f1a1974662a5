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

double P(const DiagnosedEffect& e, const char* key) {
    const auto it = e.params.find(key);
    return it == e.params.end() ? NAN : it->second;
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

}  // namespace

std::string Explain(const DiagnosedEffect& e, const ModelFit& before,
                    const DiagnosisRegion* region) {
    const std::string& n = e.name;
    const std::string axis = e.axis.value_or("");
    if (n == "obscurant") {
        return "Between " + F("%.1f", P(e, "t0")) + " s and " + F("%.1f", P(e, "t1")) +
               " s, beams " + F("%.0f", P(e, "beam0")) + "-" + F("%.0f", P(e, "beam1")) +
               " read short or not at all where the scene has surfaces: smoke backscatter and "
               "attenuation the "
               "nominal model leaves out; fitted visibility " +
               F("%.3g", P(e, "visibility_m")) + " m" + Improvement(e, before, false) + ".";
    }
    if (n == "downwash_clearing") {
        return "Inside the smoke, the beams within " + F("%.1f", P(e, "half_angle_deg")) +
               " deg of the middle beam see the surfaces as in clear air: the rotor's downwash "
               "clears a sector "
               "beneath the sensor" +
               Improvement(e, before, false) + ".";
    }
    if (n == "range_bias") {
        return Span(region) + ", ranges read " + F("%+.1f", 100 * P(e, "bias_m")) +
               " cm from the true distance: a constant range offset the nominal model leaves out "
               "(calibration)" +
               Improvement(e, before, false) + ".";
    }
    if (n == "range_scale") {
        return Span(region) + ", ranges read " + F("%+.2f", 100 * P(e, "scale")) +
               " % of the distance long: a range scale error (clock or calibration) the nominal "
               "model leaves out" +
               Improvement(e, before, false) + ".";
    }
    if (n == "warmup_drift") {
        return "Ranges start " + F("%+.1f", 100 * P(e, "amplitude_m")) +
               " cm off and settle with a time constant of " + F("%.3g", P(e, "time_constant_s")) +
               " s: the sensor warming up, which the nominal model leaves out" +
               Improvement(e, before, false) + ".";
    }
    if (n == "noise_level") {
        return "The range noise is " + F("%.2f", 100 * P(e, "sd_m")) +
               " cm (sd), not the nominal 1.11 cm: a noisier (or quieter) unit or surface" +
               Improvement(e, before, false) + ".";
    }
    if (n == "mount_misalignment") {
        return "The scanner is mounted turned by roll " + F("%.2f", P(e, "roll") * 180 / M_PI) +
               ", pitch " + F("%.2f", P(e, "pitch") * 180 / M_PI) + ", yaw " +
               F("%.2f", P(e, "yaw") * 180 / M_PI) +
               " deg from what recording.json declares: edges and slopes fall where the declared "
               "mount does not "
               "put them" +
               Improvement(e, before, false) + ".";
    }
    if (n == "pose_latency") {
        return "Scans are stamped " + F("%.0f", 1000 * P(e, "latency_s")) +
               " ms after the moment they were taken: edges are seen where the carriage was that "
               "much earlier" +
               Improvement(e, before, false) + ".";
    }
    if (n == "mixed_pixels") {
        return "At depth edges the readings fall between foreground and background: a beam "
               "footprint of " +
               F("%.1f", 1000 * P(e, "beam_divergence_rad")) +
               " mrad straddling the edge (mixed pixels), which the nominal model's thin beams "
               "leave out" +
               Improvement(e, before, false) + ".";
    }
    if (n == "servo_lag") {
        return Span(region) + ", the " + axis +
               " encoder trails its setpoint: a first-order servo lag of " +
               F("%.3g", P(e, "time_constant_s")) + " s the nominal model leaves out" +
               Improvement(e, before, true) + ".";
    }
    if (n == "velocity_limit") {
        return Span(region) + ", axis " + axis + " moves no faster than " +
               F("%.3g", P(e, "v_max")) +
               " (m or rad)/s although commanded faster: a speed limit in the drive" +
               Improvement(e, before, true) + ".";
    }
    if (n == "stiction") {
        return Span(region) + ", axis " + axis + " does not follow motion commanded slower than " +
               F("%.3g", P(e, "v_min")) +
               " (m or rad)/s: stiction above the nominal minimum speed" +
               Improvement(e, before, true) + ".";
    }
    return n;
}

}  // namespace sistr::diagnose
