# Point landmarks: the range-bearing observation model, the pole/tree/reflector extractor,
# EKF-SLAM and FastSLAM behind one interface, and batch optimisation of landmark graphs.
cairn_library(landmarks
  SOURCES range_bearing.cpp pose_increment.cpp landmark_extractor.cpp data_association.cpp ekf_slam.cpp fastslam.cpp
          landmark_slam.cpp landmark_graph_optimizer.cpp
  DEPS cairn::core cairn::io cairn::mapping cairn::particle_slam Eigen3::Eigen)
cairn_tests(landmarks
  SOURCES range_bearing_test.cpp pose_increment_test.cpp landmark_extractor_test.cpp data_association_test.cpp
          ekf_slam_test.cpp fastslam_test.cpp landmark_graph_optimizer_test.cpp
  DEPS cairn::landmarks)
