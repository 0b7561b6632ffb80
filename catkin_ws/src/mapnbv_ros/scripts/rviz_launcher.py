#!/usr/bin/python3
"""rviz for a MAP-NBV team (rviz:=true in sim_team.launch, team.launch, main_job.launch).

Writes the configuration for the team's size (make_rviz_config.py) to
$ROS_HOME/mapnbv_rviz/team_<N>.rviz (or --out) and replaces itself with rviz on it; the arguments
it does not know (roslaunch's __name:=..., __log:=...) go to rviz. rviz is optional: without the
rviz binary, or without a display, it says so and exits non-zero (the rest of the launch runs on).

    rviz_launcher.py --robots 3 --scene config/default_scene.yaml [--object-size 20]
"""
import os
import shutil
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import make_rviz_config  # noqa: E402


def main(argv):
    p = make_rviz_config.build_parser(__doc__)
    p.add_argument("--out", "-o", default="", help="where to write the configuration "
                   "(default $ROS_HOME/mapnbv_rviz/team_<N>.rviz)")
    p.add_argument("--rviz", default=os.environ.get("MAPNBV_RVIZ", "rviz"),
                   help="the rviz executable (default: $MAPNBV_RVIZ or rviz on PATH)")
    args, rviz_args = p.parse_known_args(argv)
    rviz = shutil.which(args.rviz)
    if rviz is None:
        print("rviz_launcher: the rviz executable '%s' was not found on PATH: install it "
              "(Debian: apt-get install rviz) or launch without rviz:=true" % args.rviz, file=sys.stderr)
        return 2
    if not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY") or os.environ.get("QT_QPA_PLATFORM")):
        print("rviz_launcher: no display (DISPLAY is not set): run on a desktop, with X forwarding, or "
              "under a virtual one, e.g. xvfb-run -a roslaunch ...", file=sys.stderr)
        return 2
    try:
        config = make_rviz_config.config_from_args(args)
    except (make_rviz_config.SceneError, ValueError) as e:
        print("rviz_launcher: %s" % e, file=sys.stderr)
        return 2
    out = args.out
    if not out:
        ros_home = os.environ.get("ROS_HOME") or os.path.join(os.path.expanduser("~"), ".ros")
        out = os.path.join(ros_home, "mapnbv_rviz", "team_%d.rviz" % args.robots)
    make_rviz_config.write(out, config)
    print("rviz_launcher: %d-robot configuration written to %s; starting %s" % (args.robots, out, rviz), flush=True)
    os.execv(rviz, [rviz, "-d", out] + rviz_args)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
