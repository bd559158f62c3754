# The explorer's side of the graphics: the desktop GUI (explorer/, with
# FEMXDEM_BUILD_GUI) and the renderer's test data and PNG tool (demo/, with
# the headless context it draws through). The renderer itself (render/) and
# the headless context (../headless/offscreen/) are added before this, from
# the top level and headless/: the CLI's frames need them, GUI or not. The
# engine itself never touches GL.
if(TARGET femxdem_offscreen)
  add_subdirectory(demo)
endif()
if(FEMXDEM_BUILD_GUI)
  add_subdirectory(explorer)
endif()
