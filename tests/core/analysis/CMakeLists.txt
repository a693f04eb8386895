# The simulator (geste_sim) gives sessions with known truth; nlohmann-json reads the scipy golden
# files (tests/data/analysis/, made by make_golden.py; the tests never run Python).
geste_add_test_suite(geste_analysis_tests DEPENDS geste_analysis geste_sim geste_io nlohmann_json::nlohmann_json)
