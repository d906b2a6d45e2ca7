#pragma once

// People walking through the simulated world: discs that walk their own path there and
// back at a steady pace. The lidar and the sonar see them and the robot's bumper stops on
// them, so a mapper fed by the simulator must keep them out of its map (moving objects).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/options.h"
#include "sim/world.h"

namespace cairn::sim {

struct Person {
  std::vector<std::vector<double>> path_xy_m;  // two or more [x, y]; walked to the end and back
  double speed_mps = 1.2;                      // a walking pace
  double radius_m = 0.2;                       // the disc the lidar sees (a torso)
  double start_s = 0.0;                        // how far along the walk the person is at time 0
  template <class V> void visit(V& v) {
    v("path_xy_m", path_xy_m);
    v("speed_mps", speed_mps, options::Range(0.0, 5.0));
    v("radius_m", radius_m, options::Range(0.05, 2.0));
    v("start_s", start_s, options::AtLeast(0.0));
  }
  bool isValid(std::string* error) const {
    if (path_xy_m.size() < 2) {
      *error = "a person's path_xy_m needs two or more points";
      return false;
    }
    for (const auto& p : path_xy_m) {
      if (p.size() != 2) {
        *error = "each point of path_xy_m is [x, y]";
        return false;
      }
    }
    return true;
  }
};

// Where everyone is at one time.
class Crowd {
 public:
  explicit Crowd(const std::vector<Person>& people);
  bool empty() const { return walkers_.empty(); }
  // Moves everyone to t_s seconds after the start.
  void setTime(double t_s);
  const std::vector<Eigen::Vector2d>& positions() const { return positions_; }
  // The nearest person along the ray within max_range_m (from outside their disc).
  std::optional<double> raycast(const Eigen::Vector2d& origin, const Eigen::Vector2d& direction, double max_range_m) const;
  // True if a disc of radius_m at p touches nobody.
  bool isFree(const Eigen::Vector2d& p, double radius_m) const;

 private:
  struct Walker {
    std::vector<Eigen::Vector2d> points;
    std::vector<double> along;  // path length at each point
    double speed_mps, radius_m, start_s;
  };
  static Eigen::Vector2d positionOf(const Walker& w, double t_s);
  std::vector<Walker> walkers_;
  std::vector<Eigen::Vector2d> positions_;
};

// The static world with the crowd as it is now: what the sensors and the bumper meet.
class WorldWithPeople : public World {
 public:
  WorldWithPeople(std::shared_ptr<const World> world, const Crowd& crowd) : world_(std::move(world)), crowd_(crowd) {}
  std::optional<double> raycast(const Eigen::Vector2d& origin, const Eigen::Vector2d& direction, double max_range_m,
                                Ray ray = Ray::kLight) const override;
  bool isFree(const Eigen::Vector2d& p, double radius_m) const override {
    return world_->isFree(p, radius_m) && crowd_.isFree(p, radius_m);
  }
  std::pair<Eigen::Vector2d, Eigen::Vector2d> bounds() const override { return world_->bounds(); }

 private:
  std::shared_ptr<const World> world_;
  const Crowd& crowd_;
};

}  // namespace cairn::sim
