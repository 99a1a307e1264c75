# cranelab_ui_view3d: the OpenSceneGraph 3-D view of the crane (CraneView3D: a QWidget hosting a
# QOpenGLWindow).
# OSG stays private: the public header crane_view_3d.h includes no OSG header (pimpl), so the
# main window that includes it does not pay the ~4 s per translation unit of <osgViewer/Viewer>.
find_package(OpenSceneGraph 3.6 REQUIRED COMPONENTS osgViewer osgGA osgDB osgUtil)

# FindOpenSceneGraph gives only variables, no imported targets: wrap them once.
if(NOT TARGET cranelab_osg)
  add_library(cranelab_osg INTERFACE)
  target_include_directories(cranelab_osg SYSTEM INTERFACE ${OPENSCENEGRAPH_INCLUDE_DIRS})
  target_link_libraries(cranelab_osg INTERFACE ${OPENSCENEGRAPH_LIBRARIES})
endif()

add_library(cranelab_ui_view3d STATIC
  crane_view_3d.cpp
  crane_scene.cpp
  crane_pose.cpp
  camera_fit.cpp
  text_label.cpp
  mesh_builder.cpp
  payload_trail.cpp
  frame_rate_counter.cpp
)
# Consumers include "view3d/crane_view_3d.h".
target_include_directories(cranelab_ui_view3d PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(cranelab_ui_view3d
  PUBLIC cranelab_core Qt6::Widgets
  PRIVATE cranelab_osg Qt6::OpenGL)
