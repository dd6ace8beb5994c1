find_package(OpenGL REQUIRED COMPONENTS OpenGL)
find_package(assimp REQUIRED)

# Every .cpp of the viewer: a new panel is its own two files plus one line in panel_registry.cpp.
file(GLOB GW_VIEWER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/render/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/panels/*.cpp)
add_library(gwviewer STATIC ${GW_VIEWER_SOURCES})
target_include_directories(gwviewer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} /usr/include/imgui)
gw_unity(gwviewer 8)
# The sanitizer tree checks the core library's logic at -O1; the drawing code runs there only in
# the GL smoke tests, and at -O0 it compiles in half the time (its PCH takes the same flags).
if(GW_SANITIZE)
  target_compile_options(gwviewer PRIVATE -O0)
endif()
target_precompile_headers(gwviewer PRIVATE <imgui.h> <Eigen/Core> <algorithm> <cmath> <map>
                          <memory> <string> <vector>)
# Debian's libimgui.a carries the GLFW and OpenGL 3 backends; its font code needs libstb.
target_link_libraries(gwviewer PUBLIC gwcore imgui stb OpenGL::OpenGL assimp::assimp ${CMAKE_DL_LIBS})
