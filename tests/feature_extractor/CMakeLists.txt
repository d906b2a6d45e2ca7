cairn_integration_test(feature_extractor_offline_test SOURCES feature_extractor_offline_test.cpp
  DEPS cairn::bus NEEDS cairn-sim cairn-feature-extractor)
