"""A climbing controller in Python: a clock-driven wave gait that rears up its backbone while
the ultrasonic sensors see something ahead, and lifts a front leg higher when its infrared
sensor touches an edge. Not the paper's controller: a small example of the SDK.

Run it (from the source tree after a build, or from an installed prefix's bin/):
    amosclimb run step_09cm --set controller.type=python \
        --set controller.python=examples/controllers/rear_up_wave.py:RearUpWave
Score it:
    amosclimb bench --set controller.type=python \
        --set controller.python=$PWD/examples/controllers/rear_up_wave.py:RearUpWave --quick
"""
import math

# joint order of the SDK: R1 R2 R3 L1 L2 L3 (TC, CTr, FTi each), then the backbone BJ
LEGS = 6
BJ = 18
# the built-in motor mapping: angle = mid + half * signal [deg], per joint kind
TC_MID = (25.0, -5.0, -35.0)  # front, middle, hind
TC_HALF = 25.0
CTR_MID, CTR_HALF = 45.0, 15.0
FTI_MID, FTI_HALF = -110.0, 5.0
SWING_ORDER = (2, 1, 0, 5, 4, 3)  # R3 first, then R2, R1, L3, L2, L1


class RearUpWave:
    # controller.params: name -> (default, min, max, unit, meaning)
    params = {
        "period_s": (4.4, 0.5, 60.0, "s", "gait cycle"),
        "rear_deg": (25.0, 0.0, 45.0, "deg", "backbone lift while an obstacle is ahead"),
        "us_threshold": (0.1, 0.0, 1.0, "-", "ultrasonic reading that counts as an obstacle"),
        "hold_s": (6.0, 0.0, 60.0, "s", "how long the backbone stays up after the echo ends"),
        "down_deg": (35.0, 0.0, 45.0, "deg", "backbone bend down after that, to lift the rear"),
        "down_s": (60.0, 0.0, 120.0, "s", "how long it stays bent down"),
        "edge_lift": (1.5, 1.0, 1.5, "-", "swing lift when the infrared sees an edge"),
    }

    def reset(self, seed, context):
        p = context.params
        self.period = p["period_s"]
        self.rear = math.radians(p["rear_deg"])
        self.threshold = p["us_threshold"]
        self.hold = p["hold_s"]
        self.down = math.radians(p["down_deg"])
        self.down_s = p["down_s"]
        self.edge_lift = p["edge_lift"]
        self.dt = 1.0 / context.control_rate_hz
        self.lower, self.upper = context.joint_lower, context.joint_upper
        self.steps = 0
        self.last_echo = -1e9
        self.backbone = 0.0

    def leg(self, leg, t, ir):
        """TC, CTr, FTi targets [rad] of one leg at time t."""
        phase = (t / self.period + SWING_ORDER[leg] / 6.0) % 1.0
        share = 1.0 / 6.0
        if phase < share:  # swing: lift and bring the coxa forward
            u = phase / share
            tc = -math.cos(math.pi * u)
            # an edge in front of the leg (infrared): lift higher, up to the CTr limit
            lift = math.sin(math.pi * u) * (self.edge_lift if ir > 0.0 else 1.0)
            ctr = -1.0 + 2.0 * lift
            fti = -1.0 + 2.0 * min(lift, 1.0)
        else:  # stance: push the coxa back
            u = (phase - share) / (1.0 - share)
            tc, ctr, fti = 1.0 - 2.0 * u, -1.0, -1.0
        return (math.radians(TC_MID[leg % 3] + TC_HALF * tc),
                math.radians(CTR_MID + CTR_HALF * ctr),
                math.radians(FTI_MID + FTI_HALF * fti))

    def step(self, frame):
        t = self.steps * self.dt
        self.steps += 1
        if max(frame.ultrasonic) > self.threshold:
            self.last_echo = t
        # rear up while the obstacle is ahead, then bend down to bring the rear up
        since = t - self.last_echo
        goal = self.rear if since < self.hold else -self.down if since < self.hold + self.down_s else 0.0
        self.backbone += 0.1 * (goal - self.backbone)
        targets = []
        for leg in range(LEGS):
            targets.extend(self.leg(leg, t, frame.infrared[leg]))
        targets.append(self.backbone)
        # keep every target inside the joint limits the context gives
        return [min(max(x, lo), hi) for x, lo, hi in zip(targets, self.lower, self.upper)]
