# Per-target settings for gqmesh's own code. Nothing here touches global flags, so a parent project's
# settings are left alone.

include_guard(GLOBAL)

# gq_target_options(<target>): C++20, warnings, optional -Werror and sanitizers.
function(gq_target_options target)
  target_compile_features(${target} PUBLIC cxx_std_20)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                             -Wsign-conversion -Wold-style-cast -Wnon-virtual-dtor)
    if(GQ_WARNINGS_AS_ERRORS)
      target_compile_options(${target} PRIVATE -Werror)
    endif()
    if(GQ_SANITIZE)
      target_compile_options(${target} PRIVATE -fsanitize=${GQ_SANITIZE} -fno-omit-frame-pointer
                                               -fno-sanitize-recover=all)
      target_link_options(${target} PRIVATE -fsanitize=${GQ_SANITIZE})
    endif()
  elseif(MSVC)
    target_compile_options(${target} PRIVATE /W4 /permissive-)
    if(GQ_WARNINGS_AS_ERRORS)
      target_compile_options(${target} PRIVATE /WX)
    endif()
  endif()
endfunction()

# gq_exact_fp(<target>): the sources of this target evaluate floating-point expressions exactly as
# written: no FMA contraction, no value-changing reassociation. The predicates' error bounds are
# derived for that evaluation; explicit std::fma calls remain allowed.
function(gq_exact_fp target)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -ffp-contract=off -fno-fast-math)
  elseif(MSVC)
    target_compile_options(${target} PRIVATE /fp:precise)
  endif()
endfunction()
