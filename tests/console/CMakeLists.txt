# The console over real loopback sockets: servers on port 0, started and stopped by each test.
sistr_add_test(console_tests SOURCES frame_queue_test.cpp console_server_test.cpp
    console_page_test.cpp console_live_status_test.cpp console_bind_test.cpp
    console_campaign_test.cpp
    LIBS sistr::console sistr_test_support PkgConfig::cpp-httplib nlohmann_json::nlohmann_json)

# A real browser: headless Chromium watches an accelerated run and presses Stop through the page.
# Skipped, by name, where Chromium is absent (exit 77).
add_test(NAME ConsoleChromium.ABrowserSeesTheScanAndPoseChangeAndStopsTheRunThroughThePage
    COMMAND ${SISTR_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/chromium_console_test.py
        --sistr $<TARGET_FILE:sistr>
        --example ${PROJECT_SOURCE_DIR}/experiments/examples/field_smoke.yaml
        --chromium /usr/bin/chromium)
set_tests_properties(ConsoleChromium.ABrowserSeesTheScanAndPoseChangeAndStopsTheRunThroughThePage
    PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180)

# A real browser watches a campaign (data/browsed_campaign.yaml, four runs of a few seconds on the
# wall clock): every run listed and moving through its statuses, each finished run's report and,
# at the end, the campaign's page followed from the page's links. Skipped where Chromium is absent.
add_test(NAME ConsoleChromium.ABrowserSeesEveryRunOfACampaignFinishAndFollowsItsReportsAndPage
    COMMAND ${SISTR_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/chromium_campaign_test.py
        --sistr $<TARGET_FILE:sistr>
        --campaign ${CMAKE_CURRENT_SOURCE_DIR}/data/browsed_campaign.yaml
        --chromium /usr/bin/chromium)
set_tests_properties(ConsoleChromium.ABrowserSeesEveryRunOfACampaignFinishAndFollowsItsReportsAndPage
    PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
