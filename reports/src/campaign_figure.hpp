#pragma once
// The campaign's figure: three panels against the swept value (mean range of the returns, the
// range's sd, the share of no returns), each point the mean over the value's runs with the
// runs' spread (one sd across them) as error bars.
#include <filesystem>

#include "sistr/reports/campaign_report.hpp"

namespace sistr::reports {

// Writes the PNG (1000 x 1100 px). The x axis is the swept number when one key is swept over
// numbers, else the values in the campaign's order, labelled by their short text.
void WriteCampaignFigure(const CampaignStatistics& stats, const std::filesystem::path& png);

}  // namespace sistr::reports
