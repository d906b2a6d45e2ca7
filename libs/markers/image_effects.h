#pragma once

// What a real camera adds to a rendered frame, each effect declared: exposure (gain,
// offset, gamma), Gaussian blur, motion blur, Gaussian noise, salt-and-pepper noise and
// blobs occluding parts of markers. Random draws come from the caller's seed, so a
// frame is the same every time it is rendered.

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "core/options.h"

namespace cairn::markers {

struct ImageEffects {
  double gain = 1.0;          // pixel * gain + offset, then gamma
  double gain_jitter = 0.0;   // per frame, uniform +- this
  double offset = 0.0;
  double gamma = 1.0;
  double blur_sigma_px = 0.0;
  double motion_blur_px = 0.0;  // length of a line kernel in a random direction
  double noise_sigma = 0.0;     // grey levels
  double salt_pepper_fraction = 0.0;
  int occluders = 0;            // blobs dropped onto the image
  double occluder_radius_px = 20.0;
  template <class V> void visit(V& v) {
    v("gain", gain, options::Range(0.05, 10.0));
    v("gain_jitter", gain_jitter, options::Range(0.0, 5.0));
    v("offset", offset, options::Range(-255.0, 255.0));
    v("gamma", gamma, options::Range(0.1, 10.0));
    v("blur_sigma_px", blur_sigma_px, options::Range(0.0, 20.0));
    v("motion_blur_px", motion_blur_px, options::Range(0.0, 50.0));
    v("noise_sigma", noise_sigma, options::Range(0.0, 128.0));
    v("salt_pepper_fraction", salt_pepper_fraction, options::Range(0.0, 0.5));
    v("occluders", occluders, options::Range(0, 100));
    v("occluder_radius_px", occluder_radius_px, options::Range(1.0, 1000.0));
  }
};

// Applies the effects to an 8-bit grey image in place, drawing from `seed`. Occluders
// fall near the `targets` (marker centres in pixels) when there are any, so that they
// cover parts of markers rather than empty floor.
void applyEffects(const ImageEffects& effects, uint64_t seed, const std::vector<cv::Point2f>& targets, cv::Mat* image);

}  // namespace cairn::markers
