geste_add_core_module(dsp DEPENDS geste_model)
# No fused multiply-add contraction: the SIMD variants of the filter kernel (SSE2, AVX2,
# AVX-512, chosen at run time) and the scalar per-sample path then give the same bits on every
# machine, so a session filtered in the GUI and by the CLI on another computer matches exactly.
# (FMA would save ~1 cycle of latency per section; measured not to be needed for the target.)
target_compile_options(geste_dsp PRIVATE -ffp-contract=off)
