# Golden files (tests/data/dsp/*.json, made by make_golden.py with scipy) are read with
# nlohmann-json; the tests never run Python.
geste_add_test_suite(geste_dsp_tests DEPENDS geste_dsp nlohmann_json::nlohmann_json)
# Some tests compare the SIMD kernel with the scalar biquadStep (an inline function compiled
# here) bit for bit: no FMA contraction here either, as in src/core/dsp.
target_compile_options(geste_dsp_tests PRIVATE -ffp-contract=off)
