add_library(hribench_sim STATIC
  src/geometry.cpp
  src/human_track.cpp
  src/kinematics.cpp
  src/platform_spec.cpp
  src/sonar.cpp
  src/world.cpp)
target_include_directories(hribench_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# the platform's constants only (controller/platform.h), not the algorithms
target_link_libraries(hribench_sim PUBLIC hribench_platform Eigen3::Eigen)
target_compile_options(hribench_sim PRIVATE ${HRIBENCH_WARNINGS})
