# Loaded by ctest after the discovered GoogleTest tests of tests/cli and tests/sensor
# (TEST_INCLUDE_FILES; a name not in the directory at hand is passed over):
# the longest end-to-end tests get a COST (seconds under ASan + UBSan, CI of 2026-12-19), so
# ctest starts them first and its two jobs end together. On a clean clone ctest has no timings
# of its own and would run them in the order they were declared, the longest among the last.
foreach(test_and_cost
        "Characterisation.SmokeOfFifteenMetresVisibilityBlindsTheSensorAt96Point5Centimetres=157"
        "CliLz.FieldTestFindsTheFlatRegionInBothPassesAndTheSmokesFalseObstacleOnTheRight=143"
        "CliDiagnose.TheSmokeCharacterisationNamesTheObscurantAndItsVisibility=122"
        "CliDiagnose.ADescentThroughSmokeClearedByDownwashNamesBoth=106"
        "Logs/CliMapPublicLog.StaysWithinItsMeasuredRelationErrorAndBelowOdometry/Fr079  # GetParam() = Fr079=100"
        "CliMap.APairSearchAskedOfASixDofRecordingIsAWarning=45"
        "CliMap.Fig2NoisyPassIsReconstructedWithSmallerPoseAndMapError=32"
        "CliMap.Fig2KeepsTheLedgeTruckCinderBlocksAndMatRidge=26"
        "CalibrationFig6.RerunningTheFitReproducesTheCommittedCalibration=51"
        "CalibrationFig6.FitsFromDistantStartsAgreeSoTheTwoParametersAreIdentifiable=24")
    string(FIND "${test_and_cost}" "=" at REVERSE)
    string(SUBSTRING "${test_and_cost}" 0 ${at} test)
    math(EXPR at "${at} + 1")
    string(SUBSTRING "${test_and_cost}" ${at} -1 cost)
    set_tests_properties("${test}" PROPERTIES COST ${cost})
endforeach()
