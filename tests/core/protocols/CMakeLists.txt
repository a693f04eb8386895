# Protocols against the simulator's truth (geste_sim) and the bundled samples (data/, read
# through geste_io with their .truth.json).
geste_add_test_suite(geste_protocols_tests DEPENDS geste_protocols geste_sim geste_io
                     nlohmann_json::nlohmann_json)
