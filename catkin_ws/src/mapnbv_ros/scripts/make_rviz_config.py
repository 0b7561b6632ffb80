#!/usr/bin/python3
"""Writes an rviz configuration for a MAP-NBV team of N robots.

rviz configurations are static files, so one is generated per team size:

    make_rviz_config.py --robots 3 --scene config/default_scene.yaml -o /tmp/team3.rviz

Fixed frame `world`. Per robot i (a display group robot_<i>): its fused cloud in the robot's
palette colour, its predicted cloud (semi-transparent grey), the planner's markers
(robot_<i>/visualization: candidates coloured by gain, the chosen view and path; the per-candidate
gain numbers, namespace "gains", are off), its flown path and its OctoMap's occupied cells (off:
they hide the clouds; --octomap turns robot 0's on). Team-wide: the relay's
communication links, the ground truth (off), tf, a grid. The default camera orbits the object:
focal point at the object (from the scene YAML: target position, lifted by 0.15 x size for a
bottom_center anchor), distance 2.5 x the object size, pitch 0.5 rad.

The robot palette is the one the nodes colour their markers with (mapnbv_ros/visualization.h).
"""
import argparse
import math
import os
import sys

import yaml

# Okabe & Ito (2008), black left out: as mapnbv_ros/src/visualization.cc (kOkabeIto) and mapnbv_viz.
ROBOT_PALETTE = ["#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#F0E442"]
PREDICTION_GREY = "#B4B4B4"
GROUND_TRUTH_GREY = "#E4E4E4"
DEFAULT_OBJECT_SIZE = 20.0
# Dock layout of rviz's default.rviz (rviz 1.14): Displays left, Views right, Time bottom.
QMAINWINDOW_STATE = (
    "000000ff00000000fd00000004000000000000013c0000025ffc0200000008fb0000001200530065006c006500630074"
    "0069006f006e00000001e10000009b0000006400fffffffb0000001e0054006f006f006c002000500072006f00700065"
    "0072007400690065007302000001ed000001df00000185000000a3fb000000120056006900650077007300200054006f"
    "006f02000001df000002110000018500000122fb000000200054006f006f006c002000500072006f0070006500720074"
    "006900650073003203000002880000011d000002210000017afb000000100044006900730070006c0061007900730100"
    "0000410000025f000000dd00fffffffb0000002000730065006c0065006300740069006f006e00200062007500660066"
    "006500720200000138000000aa0000023a00000294fb00000014005700690064006500530074006500720065006f0200"
    "0000e6000000d2000003ee0000030bfb0000000c004b0069006e0065006300740200000186000001060000030c000002"
    "61000000010000010f0000025ffc0200000003fb0000001e0054006f006f006c002000500072006f0070006500720074"
    "0069006500730100000041000000780000000000000000fb0000000a0056006900650077007301000000410000025f00"
    "0000b000fffffffb0000001200530065006c0065006300740069006f006e010000025a000000b2000000000000000000"
    "00000200000490000000a9fc0100000001fb0000000a00560069006500770073030000004e00000080000002e1000001"
    "9700000003000004420000003efc0100000002fb0000000800540069006d00650100000000000004420000028900ffff"
    "fffb0000000800540069006d00650100000000000004500000000000000000000001eb0000025f000000040000000400"
    "00000800000008fc0000000100000002000000010000000a0054006f006f006c00730100000000ffffffff0000000000"
    "000000"
)


def rviz_colour(hex_colour):
    """'#RRGGBB' -> rviz's 'R; G; B'."""
    h = hex_colour.lstrip("#")
    return "%d; %d; %d" % (int(h[0:2], 16), int(h[2:4], 16), int(h[4:6], 16))


def robot_colour(robot_id):
    return ROBOT_PALETTE[robot_id % len(ROBOT_PALETTE)]


class SceneError(Exception):
    pass


def object_from_scene(path, default_size=DEFAULT_OBJECT_SIZE):
    """(centre [x, y, z], size) of the scene YAML's target: position (default origin), size
    (longest side; default_size when absent or 0, e.g. a `scale`d mesh), lifted by 0.15 x size
    when anchored at its bottom centre (the default anchor)."""
    try:
        with open(path) as f:
            scene = yaml.safe_load(f) or {}
    except OSError as e:
        raise SceneError("cannot read scene file %s: %s" % (path, e.strerror))
    except yaml.YAMLError as e:
        raise SceneError("scene file %s is not valid YAML: %s" % (path, e))
    target = (scene.get("scene") or {}).get("target") if isinstance(scene, dict) else None
    if not isinstance(target, dict):
        raise SceneError("scene file %s has no scene: target: map" % path)
    position = target.get("position", [0.0, 0.0, 0.0])
    if (not isinstance(position, list) or len(position) != 3
            or not all(isinstance(v, (int, float)) and math.isfinite(v) for v in position)):
        raise SceneError("%s: scene:target:position must be three numbers, got %r" % (path, position))
    size = target.get("size", 0.0)
    if not isinstance(size, (int, float)) or not math.isfinite(size) or size < 0:
        raise SceneError("%s: scene:target:size must be a number >= 0, got %r" % (path, size))
    size = float(size) if size > 0 else float(default_size)
    centre = [float(v) for v in position]
    if target.get("anchor", "bottom_center") == "bottom_center":
        centre[2] += 0.15 * size
    return centre, size


def _nice_step(x):
    """1, 2 or 5 x 10^k closest below x (grid cell sizes)."""
    if x <= 0:
        return 1.0
    k = math.floor(math.log10(x))
    for m in (5, 2, 1):
        if m * 10 ** k <= x:
            return float(m * 10 ** k)
    return float(10 ** k)


def point_cloud(name, topic, colour, size_m, alpha=1.0, enabled=True, style="Flat Squares", transformer="FlatColor"):
    return {
        "Alpha": alpha,
        "Autocompute Intensity Bounds": True,
        "Autocompute Value Bounds": {"Max Value": 10, "Min Value": -10, "Value": True},
        "Axis": "Z",
        "Channel Name": "intensity",
        "Class": "rviz/PointCloud2",
        "Color": rviz_colour(colour),
        "Color Transformer": transformer,  # FlatColor: Color; AxisColor: by height (Axis Z)
        "Decay Time": 0,
        "Enabled": enabled,
        "Invert Rainbow": False,
        "Max Color": "255; 255; 255",
        "Min Color": "0; 0; 0",
        "Name": name,
        "Position Transformer": "XYZ",
        "Queue Size": 10,
        "Selectable": True,
        "Size (Pixels)": 3,
        "Size (m)": round(size_m, 4),
        "Style": style,
        "Topic": topic,
        "Unreliable": False,
        "Use Fixed Frame": True,
        "Use rainbow": True,
        "Value": enabled,
    }


def marker_array(name, topic, namespaces=None, enabled=True):
    return {
        "Class": "rviz/MarkerArray",
        "Enabled": enabled,
        "Marker Topic": topic,
        "Name": name,
        "Namespaces": dict(namespaces or {}),
        "Queue Size": 100,
        "Value": enabled,
    }


def path_display(name, topic, colour, width):
    return {
        "Alpha": 1,
        "Buffer Length": 1,
        "Class": "rviz/Path",
        "Color": rviz_colour(colour),
        "Enabled": True,
        "Head Diameter": 0.3,
        "Head Length": 0.2,
        "Length": 0.3,
        "Line Style": "Billboards",
        "Line Width": round(width, 4),
        "Name": name,
        "Offset": {"X": 0, "Y": 0, "Z": 0},
        "Pose Color": rviz_colour(colour),
        "Pose Style": "None",
        "Queue Size": 10,
        "Radius": 0.03,
        "Shaft Diameter": 0.1,
        "Shaft Length": 0.1,
        "Topic": topic,
        "Unreliable": False,
        "Value": True,
    }


def make_config(num_robots, centre=(0.0, 0.0, 0.0), size=DEFAULT_OBJECT_SIZE, robot_prefix="robot_",
                frame_rate=30, fixed_frame="world", octomap=False):
    """The rviz configuration (a dict, as rviz writes it) for robots 0 .. num_robots - 1."""
    if not isinstance(num_robots, int) or num_robots < 1:
        raise ValueError("num_robots must be an integer >= 1, got %r" % (num_robots,))
    if not (size > 0 and math.isfinite(size)):
        raise ValueError("object size must be > 0, got %r" % (size,))
    voxel = 0.01 * size  # fusion's default voxel (voxel_size_ratio 0.01)
    octomap_cell = 0.025 * size  # fusion's default OctoMap resolution (octomap_resolution_ratio 0.025)
    cell = _nice_step(size / 4.0)
    displays = [{
        "Alpha": 0.5,
        "Cell Size": cell,
        "Class": "rviz/Grid",
        "Color": "160; 160; 164",
        "Enabled": True,
        "Line Style": {"Line Width": 0.03, "Value": "Lines"},
        "Name": "Grid",
        "Normal Cell Count": 0,
        "Offset": {"X": 0, "Y": 0, "Z": 0},
        "Plane": "XY",
        "Plane Cell Count": int(math.ceil(6.0 * size / cell)),
        "Reference Frame": "<Fixed Frame>",
        "Value": True,
    }, {
        "Class": "rviz/TF",
        "Enabled": True,
        "Filter (blacklist)": "",
        "Filter (whitelist)": "",
        "Frame Timeout": 15,
        "Frames": {"All Enabled": True},
        "Marker Alpha": 1,
        "Marker Scale": round(0.1 * size, 3),
        "Name": "TF",
        "Show Arrows": False,
        "Show Axes": True,
        "Show Names": True,
        "Tree": {},
        "Update Interval": 0,
        "Value": True,
    }]
    for i in range(num_robots):
        ns = "/%s%d" % (robot_prefix, i)
        colour = robot_colour(i)
        displays.append({
            "Class": "rviz/Group",
            "Displays": [
                point_cloud("fused cloud", ns + "/fused_cloud", colour, voxel),
                point_cloud("predicted cloud", ns + "/predicted_cloud", PREDICTION_GREY, voxel, alpha=0.35),
                marker_array("planner", ns + "/visualization", namespaces={"gains": False}),
                path_display("flown path", ns + "/flown_path", colour, 0.0075 * size),
                point_cloud("occupied cells (OctoMap)", ns + "/octomap_occupied", colour, octomap_cell,
                            enabled=(octomap and i == 0), style="Boxes", transformer="AxisColor"),
            ],
            "Enabled": True,
            "Name": "%s%d" % (robot_prefix, i),
        })
    displays.append(marker_array("communication links", "/relay/links"))
    displays.append(point_cloud("ground truth", "/simulator/ground_truth", GROUND_TRUTH_GREY, voxel, enabled=False))
    return {
        # rviz's own default panels and their dock layout (from its default.rviz): Displays on
        # the left, Views on the right, Time at the bottom.
        "Panels": [
            {"Class": "rviz/Displays", "Help Height": 78, "Name": "Displays",
             "Property Tree Widget": {"Expanded": ["/Global Options1"], "Splitter Ratio": 0.5},
             "Tree Height": 464},
            {"Class": "rviz/Selection", "Name": "Selection"},
            {"Class": "rviz/Tool Properties", "Expanded": ["/Publish Point1"], "Name": "Tool Properties",
             "Splitter Ratio": 0.588679},
            {"Class": "rviz/Views", "Expanded": ["/Current View1"], "Name": "Views", "Splitter Ratio": 0.5},
            {"Class": "rviz/Time", "Name": "Time", "SyncMode": 0, "SyncSource": ""},
        ],
        "Preferences": {"PromptSaveOnExit": False},
        "Visualization Manager": {
            "Class": "",
            "Displays": displays,
            "Enabled": True,
            "Global Options": {
                "Background Color": "48; 48; 48",
                "Default Light": True,
                "Fixed Frame": fixed_frame,
                "Frame Rate": int(frame_rate),
            },
            "Name": "root",
            "Tools": [
                {"Class": "rviz/Interact", "Hide Inactive Objects": True},
                {"Class": "rviz/MoveCamera"},
                {"Class": "rviz/Select"},
                {"Class": "rviz/FocusCamera"},
                {"Class": "rviz/Measure"},
                {"Class": "rviz/PublishPoint", "Single click": True, "Topic": "/clicked_point"},
            ],
            "Value": True,
            "Views": {
                "Current": {
                    "Class": "rviz/Orbit",
                    "Distance": round(2.5 * size, 3),
                    "Enable Stereo Rendering": {"Stereo Eye Separation": 0.06, "Stereo Focal Distance": 1,
                                                "Swap Stereo Eyes": False, "Value": False},
                    "Field of View": 0.785398,
                    "Focal Point": {"X": round(centre[0], 3), "Y": round(centre[1], 3), "Z": round(centre[2], 3)},
                    "Focal Shape Fixed Size": True,
                    "Focal Shape Size": 0.05,
                    "Invert Z Axis": False,
                    "Name": "Current View",
                    "Near Clip Distance": 0.01,
                    "Pitch": 0.5,
                    "Target Frame": "<Fixed Frame>",
                    "Value": "Orbit (rviz)",
                    "Yaw": 0.785398,
                },
                "Saved": None,
            },
        },
        "Window Geometry": {"Displays": {"collapsed": False}, "Height": 846, "Hide Left Dock": False,
                            "Hide Right Dock": False, "QMainWindow State": QMAINWINDOW_STATE,
                            "Selection": {"collapsed": False}, "Time": {"collapsed": False},
                            "Tool Properties": {"collapsed": False}, "Views": {"collapsed": False},
                            "Width": 1200, "X": 60, "Y": 60},
    }


def dump(config):
    return yaml.safe_dump(config, sort_keys=False, default_flow_style=False, width=1000)


def build_parser(description=__doc__):
    p = argparse.ArgumentParser(description=description.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--robots", "-n", type=int, required=True, help="team size (robots 0 .. N-1)")
    p.add_argument("--scene", default="", help="simulator scene YAML: the object's position and size")
    p.add_argument("--object-size", type=float, default=DEFAULT_OBJECT_SIZE,
                   help="object size (m) when the scene gives none (default %(default)s)")
    p.add_argument("--focal", type=float, nargs=3, metavar=("X", "Y", "Z"),
                   help="camera focal point (default: the scene's object, else the origin)")
    p.add_argument("--robot-prefix", default="robot_", help="robot namespaces (default %(default)s)")
    p.add_argument("--frame-rate", type=int, default=30, help="rviz frame rate (default %(default)s)")
    p.add_argument("--octomap", action="store_true", help="show robot 0's occupied OctoMap cells from the start")
    return p


def config_from_args(args):
    """Validated configuration from parsed arguments; raises SceneError / ValueError."""
    if args.robots < 1:
        raise ValueError("--robots must be >= 1, got %d" % args.robots)
    if not (args.object_size > 0):
        raise ValueError("--object-size must be > 0, got %g" % args.object_size)
    centre, size = [0.0, 0.0, 0.0], args.object_size
    if args.scene:
        centre, size = object_from_scene(args.scene, args.object_size)
    if args.focal:
        centre = list(args.focal)
    return make_config(args.robots, centre, size, args.robot_prefix, args.frame_rate, octomap=args.octomap)


def write(path, config):
    d = os.path.dirname(os.path.abspath(path))
    os.makedirs(d, exist_ok=True)
    tmp = path + ".tmp%d" % os.getpid()
    with open(tmp, "w") as f:
        f.write("# Generated by mapnbv_ros/scripts/make_rviz_config.py; regenerate rather than edit.\n")
        f.write(dump(config))
    os.replace(tmp, path)


def main(argv=None):
    p = build_parser()
    p.add_argument("--out", "-o", default="-", help="output .rviz file (default: standard output)")
    args = p.parse_args(argv)
    try:
        config = config_from_args(args)
    except (SceneError, ValueError) as e:
        print("make_rviz_config: %s" % e, file=sys.stderr)
        return 2
    if args.out == "-":
        sys.stdout.write(dump(config))
    else:
        write(args.out, config)
    return 0


if __name__ == "__main__":
    sys.exit(main())
