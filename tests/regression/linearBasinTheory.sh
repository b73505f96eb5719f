#!/bin/bash
# The linear theory of the §6 basin (tests/regression/checks/linearBasin.py), against which the
# cylinder runs are read, checked against the theory it rests on: the wave the paddle's face makes
# keeps its height H to 2 % along the empty basin (x = 4 m, 7.8-16.2 s, after the ramp's front),
# and in a basin wide enough (20 m) that no wall returns by 16.6 s the force settles to
# MacCamy & Fuchs's within 4 % (grid h = 0.02 m, a/h = 11.5; measured in session 15: +1.4 ...
# +2.6 % over 12.6-16.2 s).
. "$(dirname "$0")/common.sh.inc"
cd "$checks"
$PY - <<'P'
import linearBasin as lb
import cylinderForce
H, T = 0.06, 1.2
t, F, E = lb.simulate(H=H, T=T, cylinder=False, end=16.6)
bad = 0
for t0, amp in lb.periods(t, E[:, 0], 7.8, T):
    ok = abs(2 * amp / H - 1) <= 0.02
    bad += not ok
    print("empty basin, x = 4 m, %5.1f-%5.1f s: H %.4f m = %.3f H%s" % (t0, t0 + T, 2 * amp, 2 * amp / H, "" if ok else "  FAIL"))
F0 = cylinderForce.ppp.maccamy_fuchs(H, T, 0.5, 0.23)[0]
t, F, _ = lb.simulate(H=H, T=T, width=20.0, end=16.6)
for t0, amp in lb.periods(t, F, 12.6, T):
    ok = abs(amp / F0 - 1) <= 0.04
    bad += not ok
    print("20 m wide basin, %5.1f-%5.1f s: force %.2f N = %.3f MacCamy & Fuchs%s" % (t0, t0 + T, amp, amp / F0, "" if ok else "  FAIL"))
raise SystemExit(1 if bad else 0)
P
echo "linearBasinTheory: ok"
