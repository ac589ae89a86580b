"""One unmodified djitellopy Tello: connect, take off, climb, fly, turn, read, land.

Usage: python single.py <drone-ip> [<cm>]   (the forward distance; default 100)
"""

import sys

from djitellopy import Tello

from common import SENT, listen, run, stepper

host = sys.argv[1]
cm = int(sys.argv[2]) if len(sys.argv) > 2 else 100
listen(Tello.LOGGER)
result = {"host": host, "steps": []}
step = stepper(result)


def main():
    tello = Tello(host)
    step("connect", tello.connect)
    result["state_keys"] = sorted(tello.get_current_state().keys())
    step("get_battery@start", tello.get_battery, check=False)
    step("takeoff", tello.takeoff)
    step("move_up(50)", lambda: tello.move_up(50))
    step("move_forward", lambda: tello.move_forward(cm))
    step("rotate_clockwise(90)", lambda: tello.rotate_clockwise(90))
    step("get_height", tello.get_height, check=False)
    try:  # a real Tello answers height? in dm ("13dm"), which djitellopy's int() cannot read
        result["query_height"] = tello.query_height()
    except ValueError as e:
        result["query_height_error"] = str(e)
    step("query_distance_tof", tello.query_distance_tof, check=False)
    step("query_battery", tello.query_battery, check=False)
    step("get_battery", tello.get_battery, check=False)
    step("get_yaw", tello.get_yaw, check=False)
    step("land", tello.land)


run(main, result, SENT)
