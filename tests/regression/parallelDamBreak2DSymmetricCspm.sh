#!/bin/bash
# parallelDamBreak2DModels.sh with symmetricCSPM: serial and 2 or 3 slabs agree particle by particle.
correction=symmetricCSPM exec bash "$(dirname "$0")/parallelDamBreak2DModels.sh"
