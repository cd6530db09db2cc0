# The core, one library per layer, lowest first (docs/architecture.md). No layer of the core draws or
# touches a window: ImGui, GLFW, GL and EGL are forbidden throughout.
set(no_ui "${WAYMARK_NO_UI}")

waymark_layer(base DIR core/base LIBS TBB::tbb Threads::Threads nlohmann_json::nlohmann_json FORBID ${no_ui})
waymark_layer(model DIR core/model DEPS base LIBS Eigen3::Eigen FORBID ${no_ui})
# 003's robot team stands on its own (no landmarks, no trajectories); the project holds its section.
waymark_layer(formation DIR core/formation DEPS model LIBS PkgConfig::NLOPT FORBID ${no_ui})
waymark_layer(project DIR core/project DEPS formation FORBID ${no_ui})
waymark_layer(estimation DIR core/estimation DEPS project FORBID ${no_ui})
# Placement (000 V-A) and Monte Carlo validation (000 V-B) side by side: neither includes the other.
waymark_layer(placement DIR core/placement DEPS estimation LIBS PkgConfig::NLOPT FORBID ${no_ui})
waymark_layer(montecarlo DIR core/montecarlo DEPS estimation FORBID ${no_ui})
waymark_layer(scene DIR core/scene DEPS estimation FORBID ${no_ui})
# What the installer puts up: the marker codes (assigned from estimation's "seen together" graph) and the
# installation list every document shows.
waymark_layer(installation DIR core/installation DEPS estimation FORBID ${no_ui})
# What comes in: floor plans (assimp, stb_image, ROS maps), LIF layouts, as-built surveys.
waymark_layer(imports DIR core/imports DEPS scene installation LIBS assimp::assimp FORBID ${no_ui})
target_include_directories(waymark_imports PRIVATE ${STB_INCLUDE_DIR})
# The plan's page layout and its two sinks (cairo for PDF, SVG with text as text).
waymark_layer(sheet DIR core/sheet DEPS scene installation LIBS PkgConfig::CAIRO FORBID ${no_ui})
target_include_directories(waymark_sheet PRIVATE ${STB_INCLUDE_DIR})
# What goes out: documents, CAD, BIM, localizer maps, printed tags, the configuration and analysis JSON.
# dxflib, libapriltag and OpenCV's ArUco module are public because the tests read the DXF back and detect
# the printed tags.
waymark_layer(exports DIR core/exports DEPS sheet LIBS assimp::assimp PkgConfig::DXFLIB PkgConfig::APRILTAG
              opencv_aruco opencv_imgproc opencv_core FORBID ${no_ui})
# The use cases every front end calls: placement with its pilot, validation + repair, comparisons, the verdict
# rows, export, import, as-built, the areas' missions.
waymark_layer(jobs DIR core/jobs DEPS placement montecarlo formation imports exports FORBID ${no_ui})
# The editor's runtime, free of any window: the worker and its typed jobs, the live session, the task runner
# and the picture cache.
waymark_layer(session DIR core/session DEPS jobs FORBID ${no_ui})

# The whole core, for the command line, the tests and the benchmarks.
add_library(waymark_core INTERFACE)
target_link_libraries(waymark_core INTERFACE waymark_session)
