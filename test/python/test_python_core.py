#!/usr/bin/env python3
"""quadrotor_sim.core, the Python module: a batch hover flown from Python
matches the offline runner's CSV (printed to 17 digits) to 1e-12, the
controllers reach a setpoint, the sensors read what a vehicle at rest feels,
and bad input raises ValueError naming what is wrong without changing any
vehicle."""
import csv
import math
import os
import subprocess
import tempfile
import unittest
import warnings

import numpy as np
import rospkg
import rostest

from quadrotor_sim import core, processes

REPO = rospkg.RosPack().get_path("quadrotor_sim")
AIRFRAME = os.path.join(REPO, "config", "airframes", "hummingbird_x.yaml")
CONTROLLER = os.path.join(REPO, "config", "controller.yaml")
DT = 0.001


def csv_list(values):
    return ",".join(repr(float(v)) for v in values)


def hover_world(m, velocity, rates, speeds):
    """M vehicles at (0, 0, 1), each placed with the same velocity, rates and rotor speeds, commanded those."""
    airframe = core.load_airframe(AIRFRAME)
    world = core.World(dt=DT)
    world.add_vehicles(airframe, np.tile([0.0, 0.0, 1.0], (m, 1)), command_timeout=1e300, sensors=False)
    x = world.states()
    x[:, 7:10] = velocity
    x[:, 10:13] = rates
    world.place(x, rotor_speeds=np.tile(speeds, (m, 1)))
    world.command_rotor_speeds(speeds)
    return world


class HoverMatchesOfflineRunner(unittest.TestCase):
    def test_quaternions_from_euler_are_rz_ry_rx(self):
        # A quarter turn about each axis alone: (cos pi/4, sin pi/4 along it).
        h = math.sqrt(0.5)
        q = core.quaternions_from_euler([math.pi / 2, 0.0, 0.0], [0.0, math.pi / 2, 0.0], [0.0, 0.0, math.pi / 2])
        np.testing.assert_allclose(q, [[h, h, 0, 0], [h, 0, h, 0], [h, 0, 0, h]], atol=1e-15)
        # Yaw after pitch: R = Rz Ry, so q = q_z q_y = (c c, -s s, c s, s c) at half angles.
        c, s = math.cos(0.15), math.sin(0.15)
        np.testing.assert_allclose(core.quaternions_from_euler([0.0], [0.3], [0.3]), [[c * c, -s * s, c * s, s * c]],
                                   atol=1e-15)
        with self.assertRaisesRegex(ValueError, "2 rolls, 1 pitches and 1 yaws"):
            core.quaternions_from_euler([0.0, 0.0], [0.0], [0.0])

    def test_a_batch_hover_matches_the_runner_csv(self):
        airframe = core.load_airframe(AIRFRAME)
        speeds = airframe.hover_speeds()
        self.assertEqual(speeds.shape, (4,))
        # T = k_f sum w^2 = m g: the hover speeds are what the file's numbers say.
        self.assertAlmostEqual(4 * 8.54858e-06 * speeds[0] ** 2, airframe.mass * airframe.gravity, places=9)
        velocity, rates = [0.3, -0.2, 0.1], [0.02, -0.01, 0.03]
        duration, m = 2.0, 3
        with tempfile.NamedTemporaryFile(suffix=".csv") as out:
            subprocess.run([processes.program("quadrotor_sim_offline"), "--airframe", AIRFRAME,
                            "--duration", repr(duration),
                            "--initial-position", "0,0,1", "--initial-velocity", csv_list(velocity),
                            "--initial-rates", csv_list(rates), "--rotor-speeds", csv_list(speeds),
                            "--output", out.name], check=True)
            with open(out.name) as f:
                rows = list(csv.DictReader(f))
        self.assertEqual(len(rows), 2001)
        names = list(core.STATE_COLUMNS) + ["rotor%d" % i for i in range(1, 5)]
        expected = np.array([[float(r[c]) for c in names] for r in rows])

        world = hover_world(m, velocity, rates, speeds)
        flown = np.empty((len(rows), m, len(names)))
        states, omega = np.empty((m, 13)), np.empty((m, 4))
        for k in range(len(rows)):
            if k:
                world.step()
            self.assertIs(world.states(out=states), states)  # filled in place, not copied
            world.rotor_speeds(out=omega)
            flown[k, :, :13], flown[k, :, 13:] = states, omega
        self.assertAlmostEqual(world.time, duration, places=12)
        worst = np.max(np.abs(flown[:, 0, :] - expected))
        print("python vs offline runner: %d rows, largest difference %.3g" % (len(rows), worst))
        self.assertLess(worst, 1e-12)
        # Every vehicle of the batch flew the same flight, bit for bit.
        for i in range(1, m):
            np.testing.assert_array_equal(flown[:, i, :], flown[:, 0, :])
        # It moved (a hover with a push), so the comparison could fail.
        self.assertGreater(np.linalg.norm(flown[-1, 0, :3] - flown[0, 0, :3]), 0.5)


class Threads(unittest.TestCase):
    def test_two_threads_step_the_same_bits_as_one(self):
        airframe = core.load_airframe(AIRFRAME)
        m = 9
        u = np.outer(1.0 + 0.002 * np.arange(m), airframe.hover_speeds())
        u[:, 0] *= 1.003
        flown = []
        for threads in (1, 2):
            world = core.World(dt=DT, threads=threads)
            world.add_vehicles(airframe, np.column_stack([np.arange(m), np.zeros(m), np.ones(m)]),
                               start_at_hover=True, sensors=False)
            world.command_rotor_speeds(u)
            world.step(300)
            flown.append(world.states())
        np.testing.assert_array_equal(flown[0], flown[1])
        self.assertGreater(np.ptp(flown[0][:, 2]), 0.005)  # the vehicles flew different flights


class Controllers(unittest.TestCase):
    def test_position_level_reaches_the_setpoint(self):
        airframe = core.load_airframe(AIRFRAME)
        world = core.World(dt=DT)
        m = 4
        world.add_vehicles(airframe, np.array([[2.0 * i, 0.0, 1.0] for i in range(m)]), start_at_hover=True,
                           sensors=False)
        ctl = core.Controllers(world, core.load_controller_params(CONTROLLER))
        self.assertEqual(len(ctl), m)
        goal = np.array([[2.0 * i + 1.0, -0.5, 1.5, 0.5] for i in range(m)])
        for _ in range(800):  # 8 s at 100 Hz
            u = ctl.update("position", goal, 0.01)
            self.assertEqual(u.shape, (m, 4))
            world.step(10)
        x = world.states()
        np.testing.assert_allclose(x[:, :3], goal[:, :3], atol=0.02)
        yaw = 2.0 * np.arctan2(x[:, 6], x[:, 3])  # a level body: q = (cos psi/2, 0, 0, sin psi/2)
        np.testing.assert_allclose(yaw, 0.5, atol=0.01)
        np.testing.assert_allclose(x[:, 7:], 0.0, atol=0.02)

    def test_wrench_level_of_the_weight_holds_a_hover(self):
        airframe = core.load_airframe(AIRFRAME)
        world = core.World(dt=DT)
        world.add_vehicles(airframe, np.array([[0.0, 0.0, 1.0]]), start_at_hover=True, command_timeout=10.0,
                           sensors=False)
        ctl = core.Controllers(world, core.load_controller_params(CONTROLLER))
        weight = airframe.mass * airframe.gravity
        u = ctl.update("wrench", np.array([weight, 0.0, 0.0, 0.0]), 0.01)
        np.testing.assert_allclose(u[0], airframe.hover_speeds(), rtol=1e-12)
        u = ctl.update("wrench", np.array([1.1 * weight, 0.0, 0.0, 0.0]), 0.01)
        world.step(1000)
        # 10 % more thrust than the weight: after 1 s climbing at 0.1 g t, less what the rotors' lag
        # (tau_m about 1/80 s) costs, about 0.1 g tau_m.
        vz = world.states()[0, 9]
        self.assertGreater(vz, 0.1 * airframe.gravity * (1.0 - 0.05))
        self.assertLess(vz, 0.1 * airframe.gravity)


class Sensors(unittest.TestCase):
    def test_imu_at_rest_reads_g_up_on_its_steps(self):
        airframe = core.load_airframe(AIRFRAME)
        world = core.World(dt=DT, imu_rate=250.0)
        world.add_vehicles(airframe, np.array([[0.0, 0.0, 0.0], [3.0, 0.0, 0.0]]), noise=False)
        fresh = 0
        for _ in range(100):
            world.step()
            fresh += world.sensor_fresh("imu").astype(int)
        np.testing.assert_array_equal(fresh, [25, 25])  # 250 Hz of 1 kHz
        imu = world.sensor("imu")
        self.assertEqual(core.SENSOR_COLUMNS["imu"], ("t", "ax", "ay", "az", "gx", "gy", "gz"))
        np.testing.assert_allclose(imu[:, 0], 0.1, atol=1e-12)  # the last sample, at step 100
        np.testing.assert_allclose(imu[:, 1:4], [[0.0, 0.0, airframe.gravity]] * 2, atol=1e-9)
        np.testing.assert_allclose(imu[:, 4:], 0.0, atol=1e-12)

    def test_every_sensor_writes_its_columns_t_first(self):
        """SENSOR_COLUMNS comes from the core's list of sensors: each name's
        row has its columns, t first, and with every sensor on (the test
        airframe) each gives readings, stamped within the run."""
        self.assertEqual(sorted(core.SENSOR_COLUMNS),
                         ["barometer", "gps", "imu", "magnetometer", "odometry", "rangefinder"])
        airframe = core.load_airframe(os.path.join(REPO, "test", "config", "all_sensors_airframe.yaml"))
        world = core.World(dt=DT)
        world.add_vehicles(airframe, np.array([[0.0, 0.0, 1.0], [2.0, 0.0, 1.5]]), start_at_hover=True)
        fresh = {name: np.zeros(2, dtype=int) for name in core.SENSOR_COLUMNS}
        for _ in range(1000):
            world.step()
            for name in core.SENSOR_COLUMNS:
                fresh[name] += world.sensor_fresh(name).astype(int)
        for name, columns in core.SENSOR_COLUMNS.items():
            self.assertEqual(columns[0], "t", name)
            row = world.sensor(name)
            self.assertEqual(row.shape, (2, len(columns)), name)
            self.assertTrue(np.all(fresh[name] > 0), name)
            self.assertTrue(np.all((row[:, 0] > 0.5) & (row[:, 0] <= 1.0)), "%s: %s" % (name, row[:, 0]))


class StepGrid(unittest.TestCase):
    def test_every_shipped_airframe_at_steps_that_divide_no_rate(self):
        """The default rates on steps of 0.1 ms to 5 ms: each sensor samples at the
        first step at or after each n / rate, so it gives rate x time readings."""
        folder = os.path.join(REPO, "config", "airframes")
        # (<stem>.controller.yaml beside an airframe holds its controller's gains)
        files = sorted(f for f in os.listdir(folder) if f.endswith(".yaml") and not f.endswith(".controller.yaml"))
        self.assertGreaterEqual(len(files), 10)
        for name in files:
            airframe = core.load_airframe(os.path.join(folder, name))
            for dt in (0.0001, 0.0003, 0.003, 0.004, 0.005):
                world = core.World(dt=dt, odom_rate=100.0, status_rate=10.0)
                world.add_vehicles(airframe, np.array([[0.0, 0.0, 0.0]]), noise=False)
                steps = int(round(1.0 / dt))
                fresh = 0
                for _ in range(steps):
                    world.step()
                    fresh += int(world.sensor_fresh("imu")[0])
                # The default IMU's 200 Hz: one reading per 1/200 s up to the last step's time.
                self.assertEqual(fresh, int(math.floor(200.0 * steps * dt + 1e-9)), "%s dt %g" % (name, dt))
                self.assertAlmostEqual(world.time, steps * dt, places=9)

    def test_wind_moves_the_default_airframe_and_a_bare_one_warns(self):
        def drift(airframe):
            world = core.World(dt=DT)
            world.add_vehicles(airframe, np.array([[0.0, 0.0, 1.0]]), start_at_hover=True, ground=False,
                               command_timeout=1e9, sensors=False)
            with warnings.catch_warnings(record=True) as told:
                warnings.simplefilter("always")
                world.set_wind(np.array([[5.0, 0.0, 0.0]]))
            world.step(5000)
            return world.states()[0, 0], [str(w.message) for w in told]
        x, told = drift(core.load_airframe(AIRFRAME))
        self.assertGreater(x, 0.1)
        self.assertEqual(told, [])
        bare = os.path.join(REPO, "config", "airframes", "seed003.yaml")
        x, told = drift(core.load_airframe(bare))
        self.assertEqual(x, 0.0)
        self.assertEqual(len(told), 1)
        self.assertIn("seed003.yaml has no drag and no aerodynamics", told[0])


class BadInput(unittest.TestCase):
    def twins(self):
        """Two equal worlds of three hovering vehicles: one gets the bad input, the other nothing."""
        airframe = core.load_airframe(AIRFRAME)
        worlds = []
        for _ in range(2):
            w = core.World(dt=DT)
            w.add_vehicles(airframe, np.array([[0.0, 0.0, 1.0], [2.0, 0.0, 1.0], [4.0, 0.0, 1.0]]),
                           start_at_hover=True, sensors=False)
            w.command_rotor_speeds(1.01 * airframe.hover_speeds())
            worlds.append(w)
        return worlds

    def assert_untouched(self, bad, good):
        bad.step(50)
        good.step(50)
        np.testing.assert_array_equal(bad.states(), good.states())
        np.testing.assert_array_equal(bad.rotor_speeds(), good.rotor_speeds())

    def test_wrong_shapes_raise_and_change_nothing(self):
        bad, good = self.twins()
        for speeds in (np.ones((3, 3)), np.ones((2, 4)), np.ones(5), np.ones((3, 4, 1))):
            with self.assertRaisesRegex(ValueError, r"command_rotor_speeds: expected an array of shape \(3, 4\)"):
                bad.command_rotor_speeds(500.0 * speeds)
        with self.assertRaisesRegex(ValueError, r"place: states: expected an array of shape \(3, 13\)"):
            bad.place(np.zeros((3, 12)))
        with self.assertRaisesRegex(ValueError, "set_wind"):
            bad.set_wind(np.zeros((4, 3)))
        self.assert_untouched(bad, good)

    def test_nan_raises_naming_row_and_column_and_changes_nothing(self):
        bad, good = self.twins()
        speeds = np.full((3, 4), 500.0)
        speeds[2, 1] = np.nan
        with self.assertRaisesRegex(ValueError, "row 2, column rotor2 is not finite; nothing was applied"):
            bad.command_rotor_speeds(speeds)
        x = bad.states()
        x[1, 8] = np.inf
        with self.assertRaisesRegex(ValueError, "row 1, column v is not finite"):
            bad.place(x)
        x = bad.states()
        x[0, 3:7] = [1.0, 1.0, 0.0, 0.0]
        with self.assertRaisesRegex(ValueError, "row 0: the quaternion .* has norm 1.414"):
            bad.place(x)
        ctl = core.Controllers(bad, core.load_controller_params(CONTROLLER))
        ref = np.zeros((3, 4))
        ref[0, 3] = np.nan
        with self.assertRaisesRegex(ValueError, r"update\('position'\): row 0, column yaw is not finite"):
            ctl.update("position", ref, 0.01)
        with self.assertRaisesRegex(ValueError, "unknown level 'altitude' .*position, velocity"):
            ctl.update("altitude", ref, 0.01)
        with self.assertRaisesRegex(ValueError, "quaternion is zero"):
            ctl.update("attitude", np.zeros((3, 5)), 0.01)
        with self.assertRaisesRegex(ValueError, "steps must be >= 0"):
            bad.step(-1)
        self.assert_untouched(bad, good)

    def test_bad_buffers_and_names_raise(self):
        world, _ = self.twins()
        with self.assertRaisesRegex(ValueError, "out must be a C-contiguous float64"):
            world.states(out=np.zeros((3, 13), dtype=np.float32))
        with self.assertRaisesRegex(ValueError, r"out must have shape \(3, 13\)"):
            world.states(out=np.zeros((3, 12)))
        with self.assertRaisesRegex(ValueError, "out must be a C-contiguous float64"):
            world.states(out=np.zeros((13, 3)).T)
        read_only = np.zeros((3, 13))
        read_only.flags.writeable = False
        with self.assertRaisesRegex(ValueError, "read-only"):
            world.states(out=read_only)
        with self.assertRaisesRegex(ValueError, "unknown sensor 'lidar' .*imu, gps"):
            world.sensor("lidar")

    def test_file_errors_name_the_file_and_the_key(self):
        with self.assertRaises(core.AirframeError) as e:
            core.load_airframe("/nonexistent/frame.yaml")
        self.assertIsInstance(e.exception, ValueError)
        self.assertIn("/nonexistent/frame.yaml", str(e.exception))
        with open(AIRFRAME) as f:
            text = f.read().replace("mass:", "mas:", 1)
        with self.assertRaisesRegex(ValueError, "typo.yaml.*mas.*mass"):
            core.parse_airframe(text, "typo.yaml")
        with self.assertRaisesRegex(core.ConfigError, "odom_rate: 3000 Hz is above the physics rate 1000 Hz"):
            core.World(dt=0.001, odom_rate=3000.0)
        with tempfile.NamedTemporaryFile("w", suffix=".yaml") as f:
            f.write("position_p: [1, 1]\n")
            f.flush()
            with self.assertRaises(core.ControllerParamsError) as e:
                core.load_controller_params(f.name)
            self.assertIn(f.name, str(e.exception))


class Obstacles(unittest.TestCase):
    def test_a_world_file_stops_one_drone_and_crashes_the_faster(self):
        """Two drones fall onto a box 1 m tall (rotors stopped): from 0.25 m above
        its top (2.2 m/s) one lands; from 1.2 m (4.85 m/s) the other crashes."""
        with tempfile.NamedTemporaryFile("w", suffix=".yaml") as f:
            f.write("shapes:\n  - {type: box, size: [10, 10, 1], position: [0, 0, 0.5]}\n")
            f.flush()
            world = core.World(dt=0.001, world=f.name)
            airframe = core.load_airframe(AIRFRAME)
            world.add_vehicles(airframe, np.array([[0.0, 0.0, 1.5], [3.0, 0.0, 2.45]]), sensors=False)
            touched = np.zeros(2, dtype=bool)
            for _ in range(1000):
                world.step()
                touched |= world.collided()
            self.assertTrue(np.all(touched))
            np.testing.assert_array_equal(world.crashed(), [False, True])
            np.testing.assert_allclose(world.states()[:, 2], 1.25, atol=1e-3)  # on the top, 0.25 m sphere
            # One vehicle reset: its crash cleared and its start restored, the other's state kept.
            before = world.states()
            world.reset(np.array([False, True]))
            np.testing.assert_array_equal(world.crashed(), [False, False])
            np.testing.assert_array_equal(world.states()[0], before[0])
            np.testing.assert_allclose(world.states()[1, :3], [3.0, 0.0, 2.45], atol=1e-12)
            for bad, message in (([2], r"vehicle index 2 is not in \[0, 2\)"), ([1, 1], "vehicle 1 given twice"),
                                 (np.array([True]), "the mask has 1 entries"), ([0.5], "expected a bool mask or integer vehicle indices")):
                with self.assertRaisesRegex(ValueError, "reset: " + message):
                    world.reset(bad)
            world.reset()
            np.testing.assert_array_equal(world.crashed(), [False, False])
        with self.assertRaisesRegex(core.ConfigError, "nonexistent.yaml"):
            core.World(world="/nonexistent.yaml")

    def test_collided_and_crashed_say_so_of_vehicles_hitting_each_other(self):
        """With collisions two drones flown head-on (rotors stopped, falling
        alike, 1 m apart) touch: collided() says so of both on the steps they
        touch. Without a world file the crash speed is 4 m/s: at 1 m/s each
        (2 m/s closing) neither crashes; at 3 m/s each (6 m/s, less the drag
        of 0.08 s) both do."""
        for speed, crash in ((1.0, False), (3.0, True)):
            world = core.World(dt=0.001, collisions=True)
            world.add_vehicles(core.load_airframe(AIRFRAME), np.array([[0.0, 0.0, 50.0], [1.0, 0.0, 50.0]]),
                               sensors=False, ground=False)
            x = world.states()
            x[:, 7] = [speed, -speed]  # body u: level, the world's x
            world.place(x)
            touching = 0
            for _ in range(1000):
                world.step()
                hit = world.collided()
                self.assertEqual(hit[0], hit[1])
                touching += int(hit[0])
            self.assertGreaterEqual(touching, 1, speed)
            np.testing.assert_array_equal(world.crashed(), [crash, crash])
            world.reset()
            np.testing.assert_array_equal(world.crashed(), [False, False])


class RaySensors(unittest.TestCase):
    """The depth images, lidar points and laser scans of every vehicle as one
    float32 array each, against the ground plane below them (the test
    airframe: camera and scanner looking straight down, the lidar's two rings
    at -0.5 and -0.3 rad, noise off)."""

    def world_at(self, heights):
        airframe = core.load_airframe(os.path.join(REPO, "test", "config", "all_sensors_airframe.yaml"))
        world = core.World(dt=DT)
        positions = np.array([[4.0 * i, 0.0, h] for i, h in enumerate(heights)])
        world.add_vehicles(airframe, positions, start_at_hover=True, command_timeout=1e300)
        world.command_rotor_speeds(airframe.hover_speeds())
        return world

    def test_every_vehicles_image_cloud_and_scan_see_the_ground(self):
        heights = [2.0, 3.0]
        world = self.world_at(heights)
        self.assertTrue(np.all(np.isnan(world.depth_images())))  # before the first image
        fresh = {name: 0 for name in ("depth_camera", "lidar", "laser_scan")}
        for _ in range(1000):
            world.step()
            for name in fresh:
                fresh[name] += int(world.sensor_fresh(name)[0])
        self.assertEqual(fresh, {"depth_camera": 10, "lidar": 10, "laser_scan": 20})
        h = world.states()[:, 2]
        np.testing.assert_allclose(h, heights, atol=1e-6)
        # The camera square to the ground: z-depth h at every pixel, image (v, u) order.
        depth = world.depth_images()
        self.assertEqual((depth.shape, depth.dtype), ((2, 6, 8), np.float32))
        np.testing.assert_allclose(depth, np.broadcast_to(h[:, None, None], (2, 6, 8)), atol=1e-5)
        out = np.empty((2, 6, 8), dtype=np.float32)
        self.assertIs(world.depth_images(out=out), out)
        # The lidar level at the centre: ring r, column j at r * 8 + j, each
        # point h below it, at h / tan(-elevation) across the ground.
        points = world.lidar_points()
        self.assertEqual((points.shape, points.dtype), ((2, 16, 3), np.float32))
        for i in range(2):
            np.testing.assert_allclose(points[i, :, 2], -h[i], atol=1e-5)
            across = np.hypot(points[i, :, 0], points[i, :, 1])
            for ring, elevation in enumerate((-0.5, -0.3)):
                np.testing.assert_allclose(across[8 * ring:8 * ring + 8], h[i] / math.tan(-elevation), rtol=1e-5)
            # Column j at azimuth -pi + j 2 pi / 8 (the full turn from -pi).
            azimuth = np.arctan2(points[i, :8, 1], points[i, :8, 0])
            want = -math.pi + np.arange(8) * math.pi / 4
            np.testing.assert_allclose(np.angle(np.exp(1j * (azimuth - want))), 0.0, atol=1e-5)
        # The scanner looking down: beam a at h / cos(a).
        scans = world.laser_scans()
        self.assertEqual((scans.shape, scans.dtype), ((2, 5), np.float32))
        angles = np.linspace(-0.5, 0.5, 5)
        np.testing.assert_allclose(scans, h[:, None] / np.cos(angles)[None, :], rtol=1e-5)

    def test_a_beam_with_no_return_is_nan_and_a_vehicle_without_the_sensor_is_refused(self):
        world = self.world_at([2.0])
        world.step(100)
        # No ground: every beam of the lidar below the horizon goes on for ever.
        airframe = core.load_airframe(os.path.join(REPO, "test", "config", "all_sensors_airframe.yaml"))
        sky = core.World(dt=DT)
        sky.add_vehicles(airframe, np.array([[0.0, 0.0, 2.0]]), ground=False)
        sky.step(100)
        self.assertTrue(np.all(np.isnan(sky.lidar_points())))
        self.assertTrue(np.all(np.isposinf(sky.depth_images())))
        mixed = core.World(dt=DT)
        mixed.add_vehicles(airframe, np.array([[0.0, 0.0, 2.0]]))
        mixed.add_vehicles(core.load_airframe(AIRFRAME), np.array([[3.0, 0.0, 2.0]]))
        with self.assertRaisesRegex(ValueError, "depth_images: vehicle 1 has no depth_camera"):
            mixed.depth_images()
        with self.assertRaisesRegex(ValueError, "lidar_points: vehicle 1 has no lidar"):
            mixed.lidar_points()
        with self.assertRaisesRegex(ValueError, r"depth_images: out must have shape \(1, 6, 8\)"):
            world.depth_images(out=np.empty((1, 8, 6), dtype=np.float32))
        with self.assertRaisesRegex(ValueError, "out must be a C-contiguous float32"):
            world.laser_scans(out=np.empty((1, 5)))
        with self.assertRaisesRegex(ValueError, "unknown sensor 'depth' .*depth_camera, lidar, laser_scan"):
            world.sensor_fresh("depth")


class Options(unittest.TestCase):
    """World(...) and add_vehicles(...) take the rows of the core's option
    tables (WORLD_OPTIONS, VEHICLE_OPTIONS): their keywords, defaults, types
    and ranges, one check for every front end."""

    def test_the_keywords_and_defaults_are_the_tables(self):
        keywords = [r["keyword"] for r in core.WORLD_OPTIONS]
        self.assertEqual(keywords[:6], ["dt", "odom_rate", "imu_rate", "status_rate", "collisions", "threads"])
        defaults = {r["keyword"]: r["default"] for r in core.WORLD_OPTIONS}
        self.assertEqual(float(defaults["dt"]), 0.001)
        self.assertEqual(float(defaults["odom_rate"]), 100.0)  # the simulator node's, written once
        self.assertEqual(core.World().dt, 0.001)
        self.assertIn("collision_radius=0.25 (m)", core.World.__init__.__doc__)
        vehicle = {r["keyword"]: r for r in core.VEHICLE_OPTIONS}
        self.assertEqual(float(vehicle["command_timeout"]["default"]), 0.5)
        self.assertEqual(vehicle["command_timeout"]["range"], "> 0")

    def test_positions_keywords_and_types(self):
        self.assertEqual(core.World(0.002).dt, 0.002)  # dt first, as before
        self.assertEqual(core.World(dt=0.004, odom_rate=50, threads=2).dt, 0.004)  # an int is a number
        with self.assertRaisesRegex(core.ConfigError, "World: no option 'odom_rat'; did you mean 'odom_rate'"):
            core.World(odom_rat=50.0)
        with self.assertRaisesRegex(core.ConfigError, "World: threads must be an integer, got 1.5"):
            core.World(threads=1.5)
        with self.assertRaisesRegex(core.ConfigError, "World: collisions must be True or False, got 1"):
            core.World(collisions=1)
        with self.assertRaisesRegex(core.ConfigError, "World: dt must be > 0, got -0.001"):
            core.World(dt=-0.001)
        with self.assertRaisesRegex(core.ConfigError, r"World: collision_restitution must be \[0, 1\], got 1.5"):
            core.World(collision_restitution=1.5)
        with self.assertRaisesRegex(core.ConfigError, "World: dt given twice"):
            core.World(0.001, dt=0.002)
        world = core.World(dt=0.001)
        origin = np.zeros((1, 3))
        airframe = core.load_airframe(AIRFRAME)
        with self.assertRaisesRegex(core.ConfigError, "add_vehicles: command_timeout must be > 0, got 0"):
            world.add_vehicles(airframe, origin, command_timeout=0.0)
        with self.assertRaisesRegex(core.ConfigError, "add_vehicles: no option 'wind'"):
            world.add_vehicles(airframe, origin, wind=1.0)
        with self.assertRaisesRegex(core.ConfigError, "add_vehicles: seed must be an integer or None"):
            world.add_vehicles(airframe, origin, seed="1")
        self.assertEqual(len(world), 0)  # nothing refused was added
        # In the old positional order after yaws: start_at_hover, command_timeout.
        world.add_vehicles(airframe, origin, None, True, 0.2, noise=False)
        world.step(300)  # 0.3 s: the hover command held 0.2 s, then the rotors spin down
        self.assertTrue(np.all(world.rotor_speeds() < airframe.hover_speeds()[0] * 0.99))


if __name__ == "__main__":
    rostest.rosrun("quadrotor_sim", "python_core", "__main__")  # every TestCase above
