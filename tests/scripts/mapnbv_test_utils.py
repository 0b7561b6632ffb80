"""Helpers shared by the command-line test scenarios (each starts its own ROS master)."""
import socket


def free_port():
    """A TCP port on the loopback interface that is free right now."""
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


def ros_env(environ, port):
    """Environment for ROS processes talking to a master on 127.0.0.1:port."""
    return dict(environ, ROS_MASTER_URI="http://127.0.0.1:%d" % port, ROS_IP="127.0.0.1")
