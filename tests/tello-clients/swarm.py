"""An unmodified djitellopy TelloSwarm of three drones flies a square together.

Usage: python swarm.py <cm> <ip> <ip> <ip>   (<cm>: the side of the square, 100 in the tests)
Each leg runs through TelloSwarm.parallel (what swarm.move_forward(100) does), with every call wrapped
so that an exception is recorded instead of killing a worker thread (which would hang the swarm's
barrier for ever).
"""

import os
import sys
import threading
import traceback

from djitellopy import Tello, TelloSwarm

from common import SENT, checkpoint, emit, listen, timed

cm = int(sys.argv[1])
ips = sys.argv[2:]
listen(Tello.LOGGER)
result = {"ips": ips, "legs": []}
errors = []
lock = threading.Lock()


def leg(name, call):
    values = [None] * len(ips)

    def run(i, tello):
        try:
            values[i] = call(tello)
        except Exception as e:
            with lock:
                errors.append(f"{ips[i]} {name}: {type(e).__name__}: {e}")

    _, seconds = timed(lambda: swarm.parallel(run))
    result["legs"].append({"call": name, "values": values, "s": seconds})
    if errors:
        raise RuntimeError("; ".join(errors))
    checkpoint(name, values=values)


try:
    swarm = TelloSwarm.fromIps(ips)
    leg("connect", lambda t: t.connect())
    result["battery"] = [t.get_battery() for t in swarm]
    leg("takeoff", lambda t: t.takeoff())
    leg("move_forward", lambda t: t.move_forward(cm))
    leg("move_left", lambda t: t.move_left(cm))
    leg("move_back", lambda t: t.move_back(cm))
    leg("move_right", lambda t: t.move_right(cm))
    result["height"] = [t.get_height() for t in swarm]
    result["query_battery"] = [t.query_battery() for t in swarm]
    leg("land", lambda t: t.land())
    result["sent"] = list(SENT)
    emit({"result": result})
except Exception as e:
    result["sent"] = list(SENT)
    emit({"error": f"{type(e).__name__}: {e}", "trace": traceback.format_exc(), "result": result})
    os._exit(1)  # see single.py: no Tello.__del__ landing at shutdown
