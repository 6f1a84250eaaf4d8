#!/usr/bin/env bash
# offline.sh COMMAND...: runs COMMAND without a network (nothing the project does may reach for one,
# owl:imports included): in a new network namespace with only the loopback interface up, which the
# distributed training tests rendezvous on (127.0.0.1). Without namespaces it runs COMMAND as it is.
if unshare -n true 2>/dev/null; then
  exec unshare -n sh -c 'ip link set lo up 2>/dev/null || echo "offline.sh: could not bring up lo (iproute2 missing?)" >&2; exec "$@"' sh "$@"
fi
echo "offline.sh: unshare -n unavailable; running with the network present" >&2
exec "$@"
