# Warnings per target: femxdem_warnings(<target>...) turns them on for our own
# code only (Debian's Dear ImGui back end, compiled in gui/render, keeps its
# own). FEMXDEM_WERROR makes them errors (CI-style builds; off by default so a
# newer compiler's new warning does not break a user's build).
option(FEMXDEM_WERROR "Treat the project's compiler warnings as errors" OFF)

set(FEMXDEM_WARNING_FLAGS -Wall -Wextra -Wshadow -Wpedantic)
if(FEMXDEM_WERROR)
  list(APPEND FEMXDEM_WARNING_FLAGS -Werror)
endif()

function(femxdem_warnings)
  foreach(target IN LISTS ARGN)
    target_compile_options(${target} PRIVATE ${FEMXDEM_WARNING_FLAGS})
  endforeach()
endfunction()
