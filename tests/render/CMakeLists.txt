# The render tests read videos back with libavformat/libavcodec (mp4_probe.cc).
pkg_check_modules(LIBAV_PROBE REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil)

cartpole_add_test(NAME scene_renderer_test SOURCES scene_renderer_test.cc
  LIBS cartpole::render cartpole::model LABELS render)
# Tests the private mesh loader (render/mesh_loader.h) directly.
cartpole_add_test(NAME mesh_loader_test SOURCES mesh_loader_test.cc
  LIBS cartpole::render LABELS render)
cartpole_add_test(NAME frame_sampler_test SOURCES frame_sampler_test.cc
  LIBS cartpole::render LABELS render)
# Label `threads`: the encoder's worker thread (the tsan preset runs these with LP_NUM_THREADS=0,
# so Mesa's llvmpipe rasterizes on the calling thread: with its own rasterizer threads TSan reports
# races on mutexes and condition variables inside libOSMesa, code that is not this project's).
cartpole_add_test(NAME video_encoder_test SOURCES video_encoder_test.cc mp4_probe.cc
  LIBS cartpole::render PkgConfig::LIBAV_PROBE LABELS render threads)
cartpole_add_test(NAME run_video_test SOURCES run_video_test.cc mp4_probe.cc
  LIBS cartpole::render cartpole::model PkgConfig::LIBAV_PROBE LABELS render threads)
# Tests the private parallel renderer (render/parallel_frames.h) directly: bit-identity with one
# thread, error propagation, the bounded reorder buffer.
cartpole_add_test(NAME parallel_frames_test SOURCES parallel_frames_test.cc
  LIBS cartpole::render cartpole::model LABELS render threads)
