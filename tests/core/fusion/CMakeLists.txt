# The fusion filters against independent truth: closed forms, the simulator's ground truth,
# dsp's Butterworth design, and the BROAD benchmark's optical truth and published figures
# (tests/data/broad/, read through geste_io_hdf5).
geste_add_test_suite(geste_fusion_tests DEPENDS geste_fusion geste_sim geste_dsp geste_io geste_io_hdf5)

