#pragma once
// The LMS200's scan variants and range units (reference: 100 deg at 0.25/0.5/1 deg, 180 deg at
// 0.5/1 deg; cm or mm units) as the protocol and the measurement model both name them.
#include <cstdint>

namespace sistr::sensor {

struct LmsVariant {
    int fov_deg = 180;         // 100 or 180
    int resolution_cdeg = 50;  // 25, 50 or 100 (hundredths of a degree)
    bool millimetres = true;   // false: centimetres

    int BeamCount() const { return fov_deg * 100 / resolution_cdeg + 1; }
    double ResolutionDeg() const { return resolution_cdeg / 100.0; }
    double MetresPerUnit() const { return millimetres ? 0.001 : 0.01; }
    bool Valid() const {
        return (fov_deg == 180 && (resolution_cdeg == 50 || resolution_cdeg == 100)) ||
               (fov_deg == 100 &&
                (resolution_cdeg == 25 || resolution_cdeg == 50 || resolution_cdeg == 100));
    }
    // From the recording format's fov_deg / res_deg (e.g. 180, 0.5).
    static LmsVariant FromDegrees(double fov_deg, double res_deg, bool millimetres) {
        LmsVariant v;
        v.fov_deg = static_cast<int>(fov_deg + 0.5);
        v.resolution_cdeg = static_cast<int>(res_deg * 100.0 + 0.5);
        v.millimetres = millimetres;
        return v;
    }
    friend bool operator==(const LmsVariant&, const LmsVariant&) = default;
};

}  // namespace sistr::sensor
