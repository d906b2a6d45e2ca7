#include "fusion/observation.h"

#include <cmath>

#include "testing/catch.h"

namespace cairn::fusion {
namespace {

InputOptions twistInput() {
  InputOptions options;
  options.fuse = {false, false, false, true, true, true, false, false};
  options.variances = {1, 1, 1, 0.04, 0.01, 0.09, 1, 1};
  return options;
}

Observation twist(double vx, double vx_variance) {
  Observation o;
  o.utime = 1000;
  o.present.set(kObsX).set(kObsVx).set(kObsVy).set(kObsYawRate);
  o.z(kObsVx) = vx;
  o.covariance(kObsVx, kObsVx) = vx_variance;
  return o;
}

}  // namespace

TEST_CASE("a measurement fuses what is present and configured, with message or configured variances") {
  std::string reason;
  const auto m = prepareMeasurement(twist(0.5, 0.25), twistInput(), false, &reason);
  REQUIRE(m);
  CHECK(m->model.observables() == std::vector<int>{kObsVx, kObsVy, kObsYawRate});
  CHECK(m->z(0) == 0.5);
  CHECK(m->R(0, 0) == 0.25);  // from the message
  CHECK(m->R(1, 1) == 0.01);  // not given (0): configured
  CHECK(m->R(2, 2) == 0.09);
  InputOptions ignore_message = twistInput();
  ignore_message.use_message_covariance = false;
  CHECK(prepareMeasurement(twist(0.5, 0.25), ignore_message, false, &reason)->R(0, 0) == 0.04);
}

TEST_CASE("NaN or infinite values and covariances are rejected with a reason") {
  std::string reason;
  CHECK_FALSE(prepareMeasurement(twist(NAN, 0.25), twistInput(), false, &reason));
  CHECK(reason == "a value is not finite");
  CHECK_FALSE(prepareMeasurement(twist(INFINITY, 0.25), twistInput(), false, &reason));
  Observation bad_cov = twist(0.5, 0.25);
  bad_cov.covariance(kObsVx, kObsYawRate) = bad_cov.covariance(kObsYawRate, kObsVx) = NAN;
  bad_cov.covariance(kObsYawRate, kObsYawRate) = 0.1;
  CHECK_FALSE(prepareMeasurement(bad_cov, twistInput(), false, &reason));
  CHECK(reason == "a covariance entry is not finite");
  // A NaN in a component the input does not fuse is none of its business.
  Observation unused = twist(0.5, 0.25);
  unused.z(kObsX) = NAN;
  CHECK(prepareMeasurement(unused, twistInput(), false, &reason));
}

TEST_CASE("a covariance that is not positive semi-definite is rejected") {
  Observation o = twist(0.5, 0.25);
  o.covariance(kObsYawRate, kObsYawRate) = 0.01;
  o.covariance(kObsVx, kObsYawRate) = o.covariance(kObsYawRate, kObsVx) = 0.2;  // |rho| > 1
  std::string reason;
  CHECK_FALSE(prepareMeasurement(o, twistInput(), false, &reason));
  CHECK(reason == "the covariance is not positive semi-definite");
}

TEST_CASE("a message with nothing the input fuses is rejected") {
  Observation o;
  o.present.set(kObsX);
  std::string reason;
  CHECK_FALSE(prepareMeasurement(o, twistInput(), false, &reason));
}

}  // namespace cairn::fusion
