# The replay page: run directories in, one self-contained HTML file out. The player's own
# files (viewer/) are embedded into the library at build time as byte arrays.
hribench_bench_library(view PUBLIC hribench_core hribench_io nlohmann_json::nlohmann_json
                       PRIVATE fmt::fmt)
set(viewer_dir ${PROJECT_SOURCE_DIR}/viewer)
set(assets_header ${CMAKE_CURRENT_BINARY_DIR}/generated/viewer_assets.h)
# NAME=PATH pairs joined by '|' (a ';' would split the argument on its way to the shell)
set(assets "kPageHtml=${viewer_dir}/replay.html|kPlayerCss=${viewer_dir}/player.css")
string(APPEND assets "|kPlayerJs=${viewer_dir}/player.js")
add_custom_command(
  OUTPUT ${assets_header}
  COMMAND ${CMAKE_COMMAND} -DOUT=${assets_header} -DNAMESPACE=hribench::view::assets
          "-DFILES=${assets}" -P ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
  DEPENDS ${viewer_dir}/replay.html ${viewer_dir}/player.css ${viewer_dir}/player.js
          ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
  COMMENT "Embedding the replay player (viewer/)"
  VERBATIM)
target_sources(hribench_view PRIVATE ${assets_header})
target_include_directories(hribench_view PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
