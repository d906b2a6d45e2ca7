# The README's main job as a test: the default deployment (configs/procman/sim.yaml)
# under cairn-procman, driven by a goal the way a click on the dashboard sends it.
cairn_integration_test(default_deployment_test SOURCES default_deployment_test.cpp DEPS cairn::bus
  NEEDS cairn-procman cairn-sim cairn-feature-extractor cairn-fusion cairn-mapper cairn-planner cairn-cmd-mux cairn-logger
        cairn-dashboard)
# cairn-cmd-mux alone, offline over a written log (seconds).
cairn_integration_test(cmd_mux_offline_test SOURCES cmd_mux_offline_test.cpp DEPS cairn::bus NEEDS cairn-cmd-mux)
# The same deployment driven from Chromium (tests/dashboard/browser_goal.mjs).
cairn_integration_test(deployment_browser_test SOURCES deployment_browser_test.cpp DEPS cairn::bus
  NEEDS cairn-procman cairn-sim cairn-feature-extractor cairn-fusion cairn-mapper cairn-planner cairn-cmd-mux cairn-logger
        cairn-dashboard LABELS "integration;browser")
# configs/procman/sim_localize.yaml: localization on a saved map, driven to a goal.
cairn_integration_test(localize_deployment_test SOURCES localize_deployment_test.cpp DEPS cairn::bus cairn::localization
  NEEDS cairn-procman cairn-sim cairn-map-export cairn-localizer cairn-planner cairn-cmd-mux cairn-logger cairn-dashboard)
# The multi-host deployments (configs/procman/robot.yaml, laptop.yaml) with cairn-cmd-mux on the robot.
cairn_integration_test(laptop_deployment_test SOURCES laptop_deployment_test.cpp DEPS cairn::bus cairn::procman_control
  NEEDS cairn-procman cairn-sim cairn-feature-extractor cairn-fusion cairn-mapper cairn-planner cairn-cmd-mux cairn-logger
        cairn-dashboard)
# The default deployment's mapper on fusion's prior, and with fusion frozen.
cairn_integration_test(fused_prior_deployment_test SOURCES fused_prior_deployment_test.cpp DEPS cairn::bus cairn::procman_control
  NEEDS cairn-procman cairn-sim cairn-feature-extractor cairn-fusion cairn-mapper cairn-planner cairn-cmd-mux cairn-logger
        cairn-dashboard)
