// sistr calibrate-smoke [--write FILE]: fits the smoke model's free parameters (Ceres) to the
// seed paper's Fig. 6 statistics and prints the fit; --write stores them (the committed
// sensor/data/obscurant_calibration.json is written this way).
#include <iostream>

#include "commands.hpp"
#include "sistr/sensor/calibration_fig6.hpp"

namespace sistr::cli {

Command AddCalibrateSmokeCommand(CLI::App& app) {
    auto* command =
        app.add_subcommand("calibrate-smoke", "Fit the obscurant model to the seed paper's Fig. 6");
    auto write_path = std::make_shared<std::string>();
    command->add_option("--write", *write_path, "Write the fitted parameters to this JSON file");
    return {command, [write_path]() {
                const sensor::Fig6CalibrationOptions options;
                const sensor::CalibrationReport report = sensor::CalibrateToFig6(options);
                sensor::PrintCalibrationReport(report, options, std::cout);
                if (!write_path->empty()) {
                    sensor::WriteObscurantCalibration(
                        report.ToCalibration("sistr calibrate-smoke --write " + *write_path),
                        *write_path);
                    std::cout << "wrote " << *write_path << "\n";
                }
                return report.converged ? kExitOk : kExitError;
            }};
}

}  // namespace sistr::cli
