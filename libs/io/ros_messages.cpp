#include "io/ros_messages.h"

#include "io/byte_cursor.h"
#include "io/quaternion.h"

namespace cairn::io::ros {
namespace {

// At most this many transforms in one TFMessage; more means the count is garbage.
constexpr uint32_t kMaxTransforms = 100000;

bool read(ByteCursor& in, Header* h) {
  uint32_t sec = 0, nsec = 0;
  if (!in.read(&h->seq) || !in.read(&sec) || !in.read(&nsec) || !in.readString(&h->frame_id)) return false;
  h->stamp_ns = static_cast<int64_t>(sec) * 1000000000 + nsec;
  return true;
}

bool read(ByteCursor& in, Vector3* v) { return in.read(&v->x) && in.read(&v->y) && in.read(&v->z); }
bool read(ByteCursor& in, Quaternion* q) { return in.read(&q->x) && in.read(&q->y) && in.read(&q->z) && in.read(&q->w); }

template <size_t N> bool read(ByteCursor& in, std::array<double, N>* values) {
  for (double& v : *values) {
    if (!in.read(&v)) return false;
  }
  return true;
}

bool read(ByteCursor& in, TransformStamped* t) {
  return read(in, &t->header) && in.readString(&t->child_frame_id) && read(in, &t->translation) &&
         read(in, &t->rotation);
}

template <class F> bool decodeWhole(const std::vector<uint8_t>& data, F&& body) {
  ByteCursor in(data.data(), data.size());
  return body(in) && in.atEnd();
}

}  // namespace

bool decode(const std::vector<uint8_t>& data, LaserScan* m) {
  return decodeWhole(data, [m](ByteCursor& in) {
    return read(in, &m->header) && in.read(&m->angle_min) && in.read(&m->angle_max) && in.read(&m->angle_increment) &&
           in.read(&m->time_increment) && in.read(&m->scan_time) && in.read(&m->range_min) &&
           in.read(&m->range_max) && in.readVector(&m->ranges) && in.readVector(&m->intensities);
  });
}

bool decode(const std::vector<uint8_t>& data, Odometry* m) {
  return decodeWhole(data, [m](ByteCursor& in) {
    return read(in, &m->header) && in.readString(&m->child_frame_id) && read(in, &m->position) &&
           read(in, &m->orientation) && read(in, &m->pose_covariance) && read(in, &m->linear_velocity) &&
           read(in, &m->angular_velocity) && read(in, &m->twist_covariance);
  });
}

bool decode(const std::vector<uint8_t>& data, Imu* m) {
  return decodeWhole(data, [m](ByteCursor& in) {
    return read(in, &m->header) && read(in, &m->orientation) && read(in, &m->orientation_covariance) &&
           read(in, &m->angular_velocity) && read(in, &m->angular_velocity_covariance) &&
           read(in, &m->linear_acceleration) && read(in, &m->linear_acceleration_covariance);
  });
}

bool decode(const std::vector<uint8_t>& data, NavSatFix* m) {
  return decodeWhole(data, [m](ByteCursor& in) {
    return read(in, &m->header) && in.read(&m->status) && in.read(&m->service) && in.read(&m->latitude) &&
           in.read(&m->longitude) && in.read(&m->altitude) && read(in, &m->position_covariance) &&
           in.read(&m->position_covariance_type);
  });
}

bool decode(const std::vector<uint8_t>& data, TfMessage* m) {
  return decodeWhole(data, [m](ByteCursor& in) {
    uint32_t n = 0;
    if (!in.read(&n) || n > kMaxTransforms) return false;
    m->assign(n, TransformStamped{});
    for (auto& t : *m) {
      if (!read(in, &t)) return false;
    }
    return true;
  });
}

double yawOf(const Quaternion& q) { return yawFromQuaternion(q.x, q.y, q.z, q.w); }

}  // namespace cairn::io::ros
