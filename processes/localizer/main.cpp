// cairn-localizer: AMCL or scan-to-map localization on a saved map, live or over a log:
//   cairn-localizer --config configs/localizer/sim.yaml --offline IN.lcmlog -o OUT.lcmlog

#include "bus/runtime.h"
#include "localizer_node.h"

int main(int argc, char** argv) {
  return cairn::bus::runProcess(argc, argv, "localizer", [](cairn::bus::Runtime& rt) {
    cairn::localizer::attachLocalizer(rt, rt.loadOptions<cairn::localizer::LocalizerProcessOptions>());
  });
}
