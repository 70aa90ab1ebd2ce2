%YAML:1.0
--
# e default rig of auvplan (vision/camerwidth: [
