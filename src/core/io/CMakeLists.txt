geste_add_core_module(io DEPENDS geste_model FastFloat::fast_float dragonbox::dragonbox)
add_subdirectory(hdf5)
