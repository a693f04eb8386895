geste_add_core_module(feedback DEPENDS geste_analysis geste_attitude geste_dsp geste_model geste_io
                      nlohmann_json::nlohmann_json)
