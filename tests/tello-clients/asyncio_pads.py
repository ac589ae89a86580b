"""One unmodified tello-asyncio 2.1.3 Tello over the mission pads of scenes/tello-pads.json.

Usage: python asyncio_pads.py <drone-ip>

enable_mission_pads, set_mission_pad_detection(DOWN), go_to(…, mission_pad=1), jump(…), the state's
mission_pad and mission_pad_position, disable_mission_pads, and last a pad out of view (tello-asyncio
raises, and lands the drone itself).
tello-asyncio prints what it sends (`SEND …`) on stdout: those lines go to stderr (and are counted),
so stdout carries only the JSON lines of common.py.
"""

import asyncio
import sys

from tello_asyncio import MissionPadDetection, Tello, Vector

from common import Listen, async_stepper, checkpoint, run

host = sys.argv[1]
listen = Listen()
result = {"host": host, "steps": [], "pads": {}}
call = async_stepper(result, listen)


async def main():
    drone = Tello(drone_host=host)

    async def pads(name):
        await asyncio.sleep(0.25)  # two state lines
        state = drone.state
        p = state.mission_pad_position
        result["pads"][name] = {"mid": state.mission_pad, "x": p.x, "y": p.y, "z": p.z}

    await call("connect", drone.connect, check=False)
    await pads("connected")
    await call("enable_mission_pads", drone.enable_mission_pads, check=False)
    await call("down", lambda: drone.set_mission_pad_detection(MissionPadDetection.DOWN), check=False)
    await call("takeoff", drone.takeoff)
    await pads("over pad 1")
    await call("go_to m1", lambda: drone.go_to(Vector(50, 0, 100), 50, mission_pad=1))
    await pads("over pad 2")
    await call("jump m2 m3", lambda: drone.jump(Vector(50, 0, 100), 50, 90, 2, 3))
    await pads("over pad 3")
    await call("disable_mission_pads", drone.disable_mission_pads, check=False)
    await pads("moff")
    await call("enable_mission_pads again", drone.enable_mission_pads, check=False)
    # Pad 5 is 1 m away: an error, on which tello-asyncio lands the drone and disconnects by itself.
    try:
        await call("go_to m5", lambda: drone.go_to(Vector(0, 0, 100), 50, mission_pad=5), check=False)
        result["out_of_view"] = "no error"
    except Exception as e:
        result["out_of_view"] = f"{type(e).__name__}: {e}"
    checkpoint("after the error")


run(lambda: asyncio.run(main()), result, listen.sent)
