# cairn-mapper on the Kuemmerle benchmark's intel log (cairn-import intel.sort.bag).
extends: ../../mapper/intel.yaml
