# Headless video of runs: an OSMesa GL 3.3 core context, a scene drawn
# from the ModelDescription and the Tape only (never the physics world), a FreeType HUD, and an
# in-process H.264/MP4 encoder (libavcodec/libx264) or a PNG frame sequence (libpng).
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
find_package(Freetype REQUIRED)
find_package(PNG REQUIRED)
find_package(Threads REQUIRED)

cartpole_add_library(render
  SOURCES osmesa_context.cc gl_program.cc primitive_meshes.cc hud_text.cc scene_renderer.cc
          frame_sampler.cc video_encoder.cc png_sequence_writer.cc run_video.cc
  PUBLIC cartpole::model cartpole::core Eigen3::Eigen
  PRIVATE PkgConfig::OSMESA PkgConfig::LIBAV Freetype::Freetype PNG::PNG Threads::Threads)
target_compile_definitions(cartpole_render PRIVATE GL_GLEXT_PROTOTYPES
  CARTPOLE_HUD_FONT="/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf")
