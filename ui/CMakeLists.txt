# The operator GUI (Qt Widgets). Sub-libraries own their folders.
find_package(Qt6 6.4 REQUIRED COMPONENTS Gui Widgets OpenGL OpenGLWidgets Charts)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/view3d/CMakeLists.txt)
  add_subdirectory(view3d)  # cranelab_ui_view3d: the OpenSceneGraph crane view
endif()
