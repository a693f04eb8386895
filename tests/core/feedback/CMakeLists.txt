# The feedback engine on simulated streams (geste_sim gives the truth of every sample) and on
# the bundled samples (data/, read through geste_io).
geste_add_test_suite(geste_feedback_tests DEPENDS geste_feedback geste_sim geste_io
                     geste_analysis nlohmann_json::nlohmann_json)
