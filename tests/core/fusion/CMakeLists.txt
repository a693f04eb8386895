# The fusion filters against independent truth: closed forms, the simulator's ground truth,
# dsp's Butterworth design, and the BROAD benchmark's optical truth and published figures
# (tests/data/broad/, read through geste_io_hdf5). The reader's error tests write small HDF5
# files themselves, so the suite also uses libhdf5's C++ API directly.
find_package(HDF5 REQUIRED COMPONENTS CXX)
geste_add_test_suite(geste_fusion_tests DEPENDS geste_fusion geste_sim geste_dsp geste_io
                     geste_io_hdf5 nlohmann_json::nlohmann_json ${HDF5_LIBRARIES})
target_include_directories(geste_fusion_tests PRIVATE ${HDF5_INCLUDE_DIRS})
