// The optional modules this cartpole was built with: CMake's CARTPOLE_WITH_RENDER (render/, videos)
// and CARTPOLE_WITH_PLOTS (src/plot/, figures), both ON by default and passed to the commands as
// 1/0 definitions. Without a module, the commands and flags that need it stop with these
// messages (exit code 1) instead of disappearing from the command line.
#pragma once

namespace cartpole {

inline constexpr const char* kBuiltWithoutRender =
    "this cartpole was built without rendering (CARTPOLE_WITH_RENDER=OFF)";
inline constexpr const char* kBuiltWithoutPlots = "this cartpole was built without plots (CARTPOLE_WITH_PLOTS=OFF)";

}  // namespace cartpole
