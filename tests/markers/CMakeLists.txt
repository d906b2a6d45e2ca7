cairn_integration_test(marker_pipeline_test SOURCES marker_pipeline_test.cpp DEPS cairn::bus
  NEEDS cairn-camera-sim cairn-marker-detector cairn-localizer)
cairn_integration_test(aruco_localizer_test SOURCES aruco_localizer_test.cpp DEPS cairn::bus cairn::markers
  NEEDS cairn-camera-sim cairn-marker-detector cairn-localizer)
