# The explorer's graphics: one renderer (render/), the headless context that
# drives it (../headless/offscreen/), the renderer's test data and PNG tool (demo/),
# and the desktop GUI (explorer/). The engine itself never touches GL.

# Dear ImGui from Debian's libimgui-dev (static library, no CMake package).
find_path(FEMXDEM_IMGUI_INCLUDE_DIR imgui.h PATH_SUFFIXES imgui REQUIRED)
find_library(FEMXDEM_IMGUI_LIBRARY NAMES imgui REQUIRED)
# Debian builds imgui against the system stb (stb_truetype, stb_rect_pack).
find_library(FEMXDEM_STB_LIBRARY NAMES stb REQUIRED)
add_library(femxdem_imgui INTERFACE)
target_include_directories(femxdem_imgui SYSTEM INTERFACE ${FEMXDEM_IMGUI_INCLUDE_DIR})
target_link_libraries(femxdem_imgui INTERFACE ${FEMXDEM_IMGUI_LIBRARY} ${FEMXDEM_STB_LIBRARY})

add_subdirectory(render)
add_subdirectory(${PROJECT_SOURCE_DIR}/headless/offscreen ${PROJECT_BINARY_DIR}/headless/offscreen)
add_subdirectory(demo)
add_subdirectory(explorer)
