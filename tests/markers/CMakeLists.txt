cairn_integration_test(marker_pipeline_test SOURCES marker_pipeline_test.cpp DEPS cairn::bus
  NEEDS cairn-camera-sim cairn-marker-detector cairn-marker-localizer)
