#include "landmarks/data_association.h"

#include <algorithm>
#include <set>

namespace cairn::landmarks {

std::vector<Association> associate(int num_observations, std::vector<AssociationCandidate> candidates,
                                   const AssociationOptions& options) {
  std::vector<Association> result(static_cast<size_t>(num_observations));
  std::vector<double> nearest(static_cast<size_t>(num_observations), std::numeric_limits<double>::infinity());
  for (const auto& c : candidates) nearest[static_cast<size_t>(c.observation)] = std::min(nearest[static_cast<size_t>(c.observation)], c.d2);
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const AssociationCandidate& a, const AssociationCandidate& b) { return a.d2 < b.d2; });
  std::set<int> taken;
  for (const auto& c : candidates) {
    if (c.d2 >= options.gate_chi2) break;
    Association& a = result[static_cast<size_t>(c.observation)];
    if (a.kind == AssociationKind::kLandmark || taken.count(c.landmark)) continue;
    a = {AssociationKind::kLandmark, c.landmark, c.d2};
    taken.insert(c.landmark);
  }
  for (size_t i = 0; i < result.size(); ++i) {
    if (result[i].kind == AssociationKind::kLandmark) continue;
    result[i].d2 = nearest[i];
    result[i].kind = nearest[i] > options.new_landmark_chi2 ? AssociationKind::kNew : AssociationKind::kAmbiguous;
  }
  return result;
}

}  // namespace cairn::landmarks

namespace cairn::landmarks {

std::vector<Association> associateByIds(const std::vector<int64_t>& observation_ids,
                                        const std::vector<int64_t>& landmark_ids) {
  std::vector<Association> result(observation_ids.size());
  for (size_t i = 0; i < observation_ids.size(); ++i) {
    result[i].kind = AssociationKind::kNew;
    if (observation_ids[i] < 0) continue;
    for (size_t j = 0; j < landmark_ids.size(); ++j) {
      if (landmark_ids[j] == observation_ids[i]) {
        result[i] = {AssociationKind::kLandmark, static_cast<int>(j), 0.0};
        break;
      }
    }
  }
  return result;
}

}  // namespace cairn::landmarks
