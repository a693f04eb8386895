# The asan preset sets GESTE_SANITIZE=ON: AddressSanitizer + UndefinedBehaviorSanitizer on
# every target of the build, so a parsing or buffer mistake fails the tests loudly.
option(GESTE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(GESTE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
