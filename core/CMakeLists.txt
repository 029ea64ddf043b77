# core/: the tracker that runs on the console. Never depends on sim/ or eval/.
purkinje_add_library(NAME purkinje_core DIR ${CMAKE_CURRENT_SOURCE_DIR}
  DEPS ${OpenCV_LIBS} Eigen3::Eigen Ceres::ceres yaml-cpp nlohmann_json::nlohmann_json
       spdlog::spdlog fmt::fmt Threads::Threads)
