"""A controller for the campaign tests: the baseline law, except that the first case it flies
after the marker file named by UAVTOOLS_TEST_KILL_MARKER is removed kills its own process (a
worker killed mid-case)."""

import os

from uavtools.control.sil import controller_from


class KillOnce:
    name = "kill-once"

    def __init__(self):
        self.law = controller_from("baseline")

    def reset(self, config):
        marker = os.environ.get("UAVTOOLS_TEST_KILL_MARKER")
        if marker and not os.path.exists(marker):
            open(marker, "w").close()
            os._exit(9)
        return self.law.reset(config)

    def step(self, t, sensors, references):
        return self.law.step(t, sensors, references)
