# Per-target settings for the project's own code (never applied to dependencies).
function(wiper_configure_target target)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
    -Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual
    # Fused multiply-add changes results between machines and build types;
    # off so that the same input gives the same bytes everywhere.
    -ffp-contract=off)
  if(WIPER_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
