// 2D pose graphs (libs/io/pose_graph_reader): the first byte picks g2o, TORO or iSAM
// ('0' + format in the seeds), the rest is the file.

#include "fuzz_files.h"
#include "io/pose_graph_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  constexpr cairn::io::PoseGraphFormat kFormats[] = {cairn::io::PoseGraphFormat::kG2o, cairn::io::PoseGraphFormat::kToro,
                                                     cairn::io::PoseGraphFormat::kIsam};
  const auto format = kFormats[data[0] % 3];
  const std::string path = cairn::fuzz::writeFile("input.graph", data + 1, size - 1);
  (void)cairn::io::readPoseGraph(path, format);
  return 0;
}
