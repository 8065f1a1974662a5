// sistr regress DIR [--bless]: replay stored recordings through the analyses and compare with
// the expected results stored beside them; non-zero exit on any regression.
#include <iostream>

#include "commands.hpp"
#include "sistr/reports/regression.hpp"

namespace sistr::cli {

Command AddRegressCommand(CLI::App& app) {
    auto* command = app.add_subcommand(
        "regress", "Compare stored recordings' analyses with their expected results");
    struct Arguments {
        std::string dir;
        bool bless = false;
        bool all = false;
    };
    auto args = std::make_shared<Arguments>();
    command->add_option("DIR", args->dir, "A recording, or a folder of recordings")
        ->required()
        ->check(CLI::ExistingDirectory);
    command->add_flag("--bless", args->bless, "Record the current results as the expected ones");
    command->add_flag("--all", args->all, "Show every check, not only the failures");
    return {command, [args]() {
                if (args->bless) {
                    for (const auto& file : reports::BlessRegression(args->dir))
                        std::cout << "blessed " << file.string() << '\n';
                    return kExitOk;
                }
                const reports::RegressionResult result = reports::RunRegression(args->dir);
                std::cout << reports::FormatRegression(result, !args->all);
                return result.Passed() ? kExitOk : kExitError;
            }};
}

}  // namespace sistr::cli
