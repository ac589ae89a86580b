"""One unmodified tello-asyncio 2.1.3 Tello: connect, take off, fly forward, read, stop a move, land.

Usage: python asyncio_single.py <drone-ip> [<cm>]   (the forward distance; default 100)

tello-asyncio prints what it sends and receives (`SEND forward 100`, `RECEIVED ok`) on stdout; this
script only listens to those lines (to count the datagrams it sent) and passes them on to stderr, so
its own stdout carries the JSON lines of common.py.
"""

import asyncio
import contextlib
import sys

from tello_asyncio import Tello

from common import Listen, async_stepper, run

host = sys.argv[1]
cm = int(sys.argv[2]) if len(sys.argv) > 2 else 100
listen = Listen()
result = {"host": host, "steps": []}
step = async_stepper(result, listen)


async def main():
    drone = Tello(drone_host=host)
    await step("connect", drone.connect)  # sends command, then battery?
    await step("takeoff", drone.takeoff)
    await step("move_forward", lambda: drone.move_forward(cm))
    await step("query_battery", drone.query_battery, check=False)
    await step("speed", lambda: drone.speed, check=False)
    await step("wifi_signal_to_noise_ratio", lambda: drone.wifi_signal_to_noise_ratio, check=False)
    state = drone.state
    result["state_height"] = None if state is None else state.height

    async def forward_cut_by_stop():
        # stop() while a move runs, from another task (robagar/tello-asyncio#13): both return.
        move = asyncio.create_task(drone.move_forward(300))
        await asyncio.sleep(1.0)
        await drone.stop()
        await move
        await asyncio.sleep(2.0)  # the drone brakes and settles where stop caught it

    await step("stop", forward_cut_by_stop)
    await step("land", drone.land)
    with contextlib.redirect_stdout(listen):
        await drone.disconnect()


run(lambda: asyncio.run(main()), result, listen.sent)
