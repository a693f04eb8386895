# The simulator (geste_sim) gives sessions with known truth, the calibration module
# (geste_calibration) the device's calibration from a simulated tumble; nlohmann-json reads the numpy
# golden file (tests/data/pipeline/, made by make_golden.py; the tests never run Python).
geste_add_test_suite(geste_pipeline_tests DEPENDS geste_pipeline geste_sim geste_calibration geste_io nlohmann_json::nlohmann_json)
