# sticky_target(NAME): settings every sticky library, program and test shares:
# our warnings (as errors when STICKY_WERROR), the sanitizers when STICKY_SANITIZE.
# Applied per target, never globally, so third-party headers keep their own flags
# (they are included as SYSTEM by their imported targets).
function(sticky_target name)
  target_compile_options(${name} PRIVATE -Wall -Wextra -Wpedantic)
  if(STICKY_WERROR)
    target_compile_options(${name} PRIVATE -Werror)
  endif()
  if(STICKY_SANITIZE)
    target_compile_options(${name} PRIVATE -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
    target_link_options(${name} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()
