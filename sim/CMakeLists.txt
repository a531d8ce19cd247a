add_library(hribench_sim STATIC
  src/human_track.cpp
  src/human_behavior.cpp
  src/kinematics.cpp
  src/orca.cpp
  src/people.cpp
  src/platform_spec.cpp
  src/social_force.cpp
  src/sonar.cpp
  src/world.cpp)
target_include_directories(hribench_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# the platform's constants only (controller/platform.h), not the algorithms
target_link_libraries(hribench_sim PUBLIC hribench_platform Eigen3::Eigen)
target_compile_options(hribench_sim PRIVATE ${HRIBENCH_WARNINGS})
