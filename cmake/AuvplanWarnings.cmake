function(auvplan_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
  # GCC 12 reports a false "maybe uninitialized" inside its own avx512fintrin.h
  # when Eigen's AVX-512 kernels are inlined (GCC bug 105593); nothing of ours is involved.
  target_compile_options(${target} PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
  # Likewise a false -Wrestrict on std::string concatenation at -O3 (GCC bug 105329).
  target_compile_options(${target} PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
  if(AUVPLAN_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# Optimisation and sanitizers are applied per target, never globally.
function(auvplan_set_optimisation target)
  if(AUVPLAN_NATIVE)
    # PUBLIC: Eigen fixed-size types change alignment with the ISA, so every
    # translation unit that sees our headers must be built for the same one.
    target_compile_options(${target} PUBLIC -march=native)
  endif()
  if(AUVPLAN_SANITIZE)
    string(REPLACE ";" "," _san "${AUVPLAN_SANITIZE}")
    target_compile_options(${target} PUBLIC -fsanitize=${_san} -fno-omit-frame-pointer -fno-sanitize-recover=all)
    target_link_options(${target} PUBLIC -fsanitize=${_san})
  endif()
endfunction()
