# The editor and the GL renderer, one library per layer above the core (docs/architecture.md).
find_package(glfw3 REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

# The document the editor edits, with undo, settings and autosave: no ImGui, no GL, testable alone.
waymark_layer(ui_document DIR ui/document DEPS project FORBID "imgui|backends/|GLFW/|GL/|EGL/")
# The scene drawn through ImGui draw lists on GL, in a GLFW window or headless over EGL.
waymark_layer(ui_render DIR ui/render DEPS scene
              LIBS PkgConfig::IMGUI glfw OpenGL::OpenGL OpenGL::EGL ${CMAKE_DL_LIBS})
waymark_layer(ui_canvas DIR ui/canvas DEPS ui_document ui_render session)
waymark_layer(ui_panels DIR ui/panels DEPS ui_canvas)
# The shell: the window, the main loop, menus and shortcuts.
waymark_layer(ui_editor DIR ui/editor DEPS ui_panels)

add_library(waymark_ui INTERFACE)
target_link_libraries(waymark_ui INTERFACE waymark_ui_editor)
