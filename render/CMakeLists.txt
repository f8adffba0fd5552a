# Headless video of runs: an OSMesa GL 3.3 core context, a scene drawn
# from the ModelDescription and the Tape only (never the physics world), a FreeType HUD, and an
# in-process H.264/MP4 encoder (libavcodec/libx264) or a PNG frame sequence (libpng). Mesh visuals
# are read with assimp (Debian's libassimp-dev ships the CMake config and its assimp::assimp).
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
find_package(Freetype REQUIRED)
find_package(PNG REQUIRED)
find_package(Threads REQUIRED)
find_package(assimp REQUIRED)

cartpole_add_library(render
  SOURCES osmesa_context.cc gl_program.cc primitive_meshes.cc mesh_loader.cc hud_text.cc scene_drawing.cc scene_renderer.cc
          frame_sampler.cc parallel_frames.cc video_encoder.cc png_sequence_writer.cc run_video.cc
  PUBLIC cartpole::model cartpole::core Eigen3::Eigen
  PRIVATE PkgConfig::OSMESA PkgConfig::LIBAV Freetype::Freetype PNG::PNG Threads::Threads assimp::assimp)
target_compile_definitions(cartpole_render PRIVATE GL_GLEXT_PROTOTYPES
  CARTPOLE_HUD_FONT="/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf")
