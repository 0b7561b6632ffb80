# Sourced by every entry point: Debian's ROS environment without /opt/ros (see README).
# Debian's python3 must win over any pyenv interpreter on PATH (it has catkin_pkg and rospy).
REPO_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export REPO_ROOT
export PATH="/usr/bin:/bin:$PATH"
export ROS_HOME="${ROS_HOME:-$REPO_ROOT/.ros_home}"
export ROS_LOG_DIR="${ROS_LOG_DIR:-$ROS_HOME/log}"
mkdir -p "$ROS_HOME"
set +u
for f in /etc/catkin/profile.d/*.sh; do [ -f "$f" ] && . "$f"; done
if [ -f "$REPO_ROOT/catkin_ws/devel/setup.bash" ]; then
  . "$REPO_ROOT/catkin_ws/devel/setup.bash"
fi
