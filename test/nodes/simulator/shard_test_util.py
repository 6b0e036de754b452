"""Helpers for the sharded-swarm rostests: the reports on the barrier topic
and the simulators' warnings on /rosout."""
import threading

import rospy
from rosgraph_msgs.msg import Log

from quadrotor_sim.msg import ShardState


class BarrierWatch(object):
    """Keeps each shard's reports (ShardState on /shard_barrier) and every
    warning the nodes log."""

    def __init__(self):
        self.lock = threading.Lock()
        self.reports = {}
        self.warnings = []
        self._subs = [rospy.Subscriber("/shard_barrier", ShardState, self._report, queue_size=10000),
                      rospy.Subscriber("/rosout", Log, self._log, queue_size=1000)]

    def _report(self, msg):
        with self.lock:
            self.reports.setdefault(msg.shard, []).append(msg)

    def _log(self, msg):
        if msg.level >= Log.WARN:
            with self.lock:
                self.warnings.append(msg.msg)

    def last(self, shard):
        with self.lock:
            return self.reports[shard][-1] if self.reports.get(shard) else None

    def count(self, shard):
        with self.lock:
            return len(self.reports.get(shard, []))

    def warned(self, text):
        with self.lock:
            return [w for w in self.warnings if text in w]
