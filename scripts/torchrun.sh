#!/usr/bin/env bash
# torchrun for Debian 12: python3-torch 1.13 under Python 3.11 fails in every launch with
# "'NoneType' object has no attribute 'get'" (its Std.from_str compares an Enum with an int). This runs
# torchrun's own main with that one function fixed (no redirects, no tee); everything else is torchrun's.
#   scripts/torchrun.sh --nproc_per_node=2 --no_python ogsgg train --train T.json --val V.json -o m.safetensors
exec /usr/bin/python3 -c '
import sys
import torch.distributed.elastic.multiprocessing.api as api
api.Std.from_str = classmethod(lambda cls, value: api.Std.NONE)
from torch.distributed.run import main
sys.argv[0] = "torchrun"
main()
' "$@"
