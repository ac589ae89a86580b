"""One unmodified djitellopy Tello over the mission pads of scenes/tello-pads.json.

Usage: python pads.py <drone-ip>

enable_mission_pads, set_mission_pad_detection_direction, go_xyz_speed_mid, curve_xyz_speed_mid,
go_xyz_speed_yaw_mid (`jump`), the state's get_mission_pad_id / get_mission_pad_distance_x/y/z and
mpry, a pad out of view (djitellopy raises), disable_mission_pads.
"""

import sys
import time

from djitellopy import Tello, TelloException

from common import SENT, checkpoint, listen, run, stepper

host = sys.argv[1]
listen(Tello.LOGGER)
result = {"host": host, "steps": [], "pads": {}}
step = stepper(result)


def pads(tello, name):
    """The state line's pad fields, read after two state lines (0.2 s) so they are fresh."""
    time.sleep(0.25)
    result["pads"][name] = {
        "mid": tello.get_mission_pad_id(),
        "x": tello.get_mission_pad_distance_x(),
        "y": tello.get_mission_pad_distance_y(),
        "z": tello.get_mission_pad_distance_z(),
        "mpry": tello.get_state_field("mpry"),
    }


def main():
    tello = Tello(host)
    step("connect", tello.connect)
    pads(tello, "connected")
    step("enable_mission_pads", tello.enable_mission_pads, check=False)
    step("set_mission_pad_detection_direction(0)", lambda: tello.set_mission_pad_detection_direction(0), check=False)
    pads(tello, "mon on the ground")
    step("takeoff", tello.takeoff)
    pads(tello, "over pad 1")
    step("go_xyz_speed_mid(100, 0, 100, 50, 1)", lambda: tello.go_xyz_speed_mid(100, 0, 100, 50, 1))
    pads(tello, "over pad 3")
    step("go_xyz_speed_mid(30, -20, 90, 40, 3)", lambda: tello.go_xyz_speed_mid(30, -20, 90, 40, 3))
    pads(tello, "pad 3 frame")
    step(
        "go_xyz_speed_yaw_mid(50, 0, 100, 50, 90, 3, 4)",
        lambda: tello.go_xyz_speed_yaw_mid(50, 0, 100, 50, 90, 3, 4),
    )
    pads(tello, "over pad 4")
    step(
        "curve_xyz_speed_mid(-50, -30, 100, -100, 0, 100, 60, 4)",
        lambda: tello.curve_xyz_speed_mid(-50, -30, 100, -100, 0, 100, 60, 4),
    )
    try:
        tello.go_xyz_speed_mid(0, 0, 100, 50, 1)
        result["out_of_view"] = "no error"
    except TelloException as e:
        result["out_of_view"] = str(e)
    checkpoint("out of view")
    step("disable_mission_pads", tello.disable_mission_pads, check=False)
    pads(tello, "moff")
    step("land", tello.land)


run(main, result, SENT)
