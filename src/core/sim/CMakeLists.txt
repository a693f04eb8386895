geste_add_core_module(sim DEPENDS geste_model geste_io nlohmann_json::nlohmann_json)
