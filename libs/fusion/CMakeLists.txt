# Sensor fusion: EKF, UKF and adaptive UKF over wheel odometry, IMU, GPS and pose
# corrections, with late-input re-filtering. Pure C++: messages are converted in
# processes/fusion.
cairn_library(fusion
  SOURCES state.cpp models.cpp planar_motion_model.cpp observation_model.cpp covariance.cpp filter.cpp ekf.cpp
          unscented_transform.cpp ukf.cpp adaptive_ukf.cpp fusion_options.cpp observation.cpp filter_factory.cpp
          input_stats.cpp fuser.cpp enu.cpp
  DEPS cairn::core)
cairn_tests(fusion
  SOURCES ekf_test.cpp unscented_transform_test.cpp adaptive_ukf_test.cpp jacobian_test.cpp covariance_test.cpp
          observation_test.cpp fuser_test.cpp enu_test.cpp
  DEPS cairn::fusion)
