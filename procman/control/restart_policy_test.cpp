#include "control/restart_policy.h"

#include "testing/catch.h"

namespace cairn::procman {

TEST_CASE("a configuration error (exit code 2) is never restarted, whatever the policy") {
  for (const RestartPolicy policy : {RestartPolicy::kOnFailure, RestartPolicy::kAlways}) {
    RestartTracker tracker;
    CHECK(tracker.onExit(policy, kConfigurationErrorExitCode, 0.1, 1.0) == RestartTracker::Decision::kConfigurationError);
    // Nor after the runs before it were healthy, nor when it comes again.
    CHECK(tracker.onExit(policy, 1, 60.0, 100.0) == RestartTracker::Decision::kRestart);
    CHECK(tracker.onExit(policy, kConfigurationErrorExitCode, 60.0, 200.0) ==
          RestartTracker::Decision::kConfigurationError);
  }
  RestartTracker tracker;
  CHECK(tracker.onExit(RestartPolicy::kNever, kConfigurationErrorExitCode, 0.1, 1.0) == RestartTracker::Decision::kStayDown);
}

TEST_CASE("other failures are restarted with a growing delay, then rest as a crash loop") {
  BackOffOptions options;
  options.crash_loop_restarts = 3;
  RestartTracker tracker(options);
  CHECK(tracker.onExit(RestartPolicy::kOnFailure, 1, 0.1, 1.0) == RestartTracker::Decision::kRestart);
  CHECK(tracker.delay() == options.initial_delay_s);
  CHECK(tracker.onExit(RestartPolicy::kOnFailure, 139, 0.1, 2.0) == RestartTracker::Decision::kRestart);
  CHECK(tracker.delay() == options.initial_delay_s * options.factor);
  CHECK(tracker.onExit(RestartPolicy::kOnFailure, 1, 0.1, 3.0) == RestartTracker::Decision::kCrashLoop);
  CHECK(tracker.delay() == options.crash_loop_cooldown_s);
  // A clean exit under on_failure stays down; under always it comes back.
  CHECK(tracker.onExit(RestartPolicy::kOnFailure, 0, 60.0, 300.0) == RestartTracker::Decision::kStayDown);
  CHECK(tracker.onExit(RestartPolicy::kAlways, 0, 60.0, 400.0) == RestartTracker::Decision::kRestart);
}

}  // namespace cairn::procman
