#include "landmarks/data_association.h"

#include "testing/catch.h"

namespace cairn::landmarks {

TEST_CASE("each landmark goes to its nearest observation once, inside the gate") {
  AssociationOptions options;  // gate 9.21, new beyond 13.82
  // Observation 0 is near landmarks 0 and 1; observation 1 is nearest to landmark 0 of all.
  const auto a = associate(3, {{0, 0, 2.0}, {0, 1, 4.0}, {1, 0, 1.0}, {2, 1, 11.0}, {2, 0, 50.0}}, options);
  CHECK(a[1].kind == AssociationKind::kLandmark);
  CHECK(a[1].landmark == 0);
  CHECK(a[0].kind == AssociationKind::kLandmark);
  CHECK(a[0].landmark == 1);
  // Beyond the gate but not beyond the new-landmark distance: dropped as ambiguous.
  CHECK(a[2].kind == AssociationKind::kAmbiguous);
}

TEST_CASE("an observation far from every landmark starts a new one, as does one with no candidates") {
  AssociationOptions options;
  const auto a = associate(2, {{0, 0, 20.0}, {0, 1, 30.0}}, options);
  CHECK(a[0].kind == AssociationKind::kNew);
  CHECK(a[0].d2 == 20.0);
  CHECK(a[1].kind == AssociationKind::kNew);
}

TEST_CASE("an observation whose landmark was taken by a nearer observation is ambiguous, not new") {
  AssociationOptions options;
  const auto a = associate(2, {{0, 0, 1.0}, {1, 0, 3.0}}, options);
  CHECK(a[0].kind == AssociationKind::kLandmark);
  CHECK(a[1].kind == AssociationKind::kAmbiguous);
}

TEST_CASE("association by ids matches only equal, known ids") {
  const auto a = associateByIds({4, -1, 9}, {9, -1, 4});
  CHECK(a[0].landmark == 2);
  CHECK(a[1].kind == AssociationKind::kNew);
  CHECK(a[2].landmark == 0);
}

TEST_CASE("a new-landmark distance below the gate is invalid") {
  AssociationOptions options;
  options.new_landmark_chi2 = 5.0;
  std::string error;
  CHECK_FALSE(options.isValid(&error));
  CHECK(error.find("new_landmark_chi2") != std::string::npos);
}

}  // namespace cairn::landmarks
