#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Runs the container of a `docker run` command line with runc, from an image unpacked by umoci.

    python3 packaging/docker-run-runc.py UNPACKED-DIR [--runc-root DIR] -- run [DOCKER RUN ARGS] IMAGE [ARGS]

For checking the `docker run` lines of docs/deployment.md and of the kiosk unit on a machine
without a Docker engine (packaging/test-oci.sh): UNPACKED-DIR is `umoci unpack --image
LAYOUT:TAG UNPACKED-DIR` (its config.json, made by umoci from the image's configuration, and
rootfs/). Each docker option below is turned into what Docker would put into the container's
OCI runtime configuration, the configuration is written next to it (config.json is replaced) and
`runc run` starts the container; the exit code is the container's. IMAGE is only echoed (the
unpacked image is the one run). Unknown options are an error, not ignored.

    --user UID:GID, --group-add GID   process user and supplementary groups
    -e VAR / -e VAR=VALUE             environment (VAR alone: the caller's value, left out if unset)
    -v SRC:DST[:ro]                   bind mount (SRC must exist, as with Docker's -v of a file)
    --device PATH                     the device node (same type and numbers) and cgroup access
    --ipc=host, --network=host        no own IPC / network namespace
    --entrypoint PROG                 replaces the image's entrypoint
    --hostname NAME                   the container's host name (its own UTS namespace)
    --rm, -i, -t, -it, --name NAME    --name is the runc container id; no tty is allocated
No PATH in the image: Docker's default PATH is set, as Docker does. SIGINT and SIGTERM are passed
to the container (runc forwards them to its first process), as `docker run` does.
    --stop-timeout, --init are not supported.
What Docker adds and this does not: its seccomp and AppArmor profiles, its network (a bridge;
here a new empty network namespace with only loopback), /etc/hosts and /etc/resolv.conf.
"""
import json
import os
import signal
import stat
import subprocess
import sys

# What Docker sets when the image has no PATH (as this one: umoci keeps the image's environment).
DEFAULT_PATH = "PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin"


def die(message):
    print(f"docker-run-runc: {message}", file=sys.stderr)
    sys.exit(2)


def main(argv):
    if len(argv) < 3 or "--" not in argv:
        die("usage: docker-run-runc.py UNPACKED-DIR [--runc-root DIR] -- run [ARGS] IMAGE [ARGS]")
    split = argv.index("--")
    own, docker = argv[:split], argv[split + 1:]
    bundle = os.path.abspath(own[0])
    runc_root = None
    if len(own) == 3 and own[1] == "--runc-root":
        runc_root = own[2]
    elif len(own) != 1:
        die(f"unknown arguments {own[1:]}")
    if not docker or docker[0] != "run":
        die("the docker command must be `run`")
    template = os.path.join(bundle, "config.json.umoci")
    if not os.path.exists(template):  # keep umoci's configuration for the next run
        os.rename(os.path.join(bundle, "config.json"), template)
    with open(template) as f:
        config = json.load(f)

    process = config["process"]
    process["terminal"] = False
    env = list(process.get("env", []))
    mounts = config.setdefault("mounts", [])
    linux = config.setdefault("linux", {})
    namespaces = linux.setdefault("namespaces", [])
    devices = linux.setdefault("devices", [])
    allowed = linux.setdefault("resources", {}).setdefault("devices", [])
    entrypoint = None
    name = f"nh-{os.getpid()}"
    groups = []

    args = docker[1:]
    i = 0

    def value():
        nonlocal i
        if "=" in args[i] and args[i].startswith("--"):
            return args[i].split("=", 1)[1]
        i += 1
        if i >= len(args):
            die(f"{args[i - 1]} needs a value")
        return args[i]

    while i < len(args) and args[i].startswith("-"):
        opt = args[i].split("=", 1)[0] if args[i].startswith("--") else args[i]
        if opt in ("--rm", "-i", "-t", "-it", "-ti"):
            pass
        elif opt == "--name":
            name = value()
        elif opt == "--user":
            uid, _, gid = value().partition(":")
            process["user"] = {"uid": int(uid), "gid": int(gid or 0)}
        elif opt == "--group-add":
            groups.append(int(value()))
        elif opt in ("-e", "--env"):
            item = value()
            if "=" not in item:
                if item not in os.environ:
                    i += 1
                    continue
                item = f"{item}={os.environ[item]}"
            key = item.split("=", 1)[0]  # replaces the image's value, as Docker does
            env = [e for e in env if e.split("=", 1)[0] != key] + [item]
        elif opt in ("-v", "--volume"):
            parts = value().split(":")
            if len(parts) not in (2, 3) or not parts[0].startswith("/"):
                die(f"-v {':'.join(parts)}: only SRC:DST[:ro] with an absolute SRC")
            if not os.path.exists(parts[0]):
                die(f"-v {parts[0]}: no such file or folder on the host")
            options = ["rbind", "rprivate"] + (["ro"] if parts[2:] == ["ro"] else [])
            mounts.append({"destination": parts[1], "type": "bind", "source": parts[0],
                           "options": options})
        elif opt == "--device":
            path = value().split(":")[0]
            st = os.stat(path)
            kind = "c" if stat.S_ISCHR(st.st_mode) else "b" if stat.S_ISBLK(st.st_mode) else None
            if kind is None:
                die(f"--device {path} is not a device node")
            major, minor = os.major(st.st_rdev), os.minor(st.st_rdev)
            devices.append({"path": path, "type": kind, "major": major, "minor": minor,
                            "fileMode": stat.S_IMODE(st.st_mode), "uid": st.st_uid,
                            "gid": st.st_gid})
            allowed.append({"allow": True, "type": kind, "major": major, "minor": minor,
                            "access": "rwm"})
        elif opt in ("--ipc", "--network", "--net"):
            if value() != "host":
                die(f"{opt}: only 'host' is supported")
            kind = "ipc" if opt == "--ipc" else "network"
            namespaces[:] = [n for n in namespaces if n.get("type") != kind]
        elif opt == "--entrypoint":
            entrypoint = value()
        elif opt in ("--hostname", "-h"):
            config["hostname"] = value()
        else:
            die(f"unsupported docker run option {args[i]}")
        i += 1
    if i >= len(args):
        die("no image named")
    print(f"docker-run-runc: image {args[i]} (the unpacked one in {bundle}), container {name}",
          file=sys.stderr)
    rest = args[i + 1:]
    process["args"] = ([entrypoint] if entrypoint else process["args"][:1]) + rest
    if not any(e.startswith("PATH=") for e in env):
        env.insert(0, DEFAULT_PATH)
    process["env"] = env
    if groups:
        process["user"]["additionalGids"] = groups
    config["root"] = {"path": os.path.join(bundle, "rootfs"), "readonly": False}
    with open(os.path.join(bundle, "config.json"), "w") as f:
        json.dump(config, f, indent=1)
    runc = ["runc"] + (["--root", runc_root] if runc_root else [])
    child = subprocess.Popen(runc + ["run", "--bundle", bundle, name])
    # As `docker run` does: SIGINT/SIGTERM go to the container (runc passes them on).
    for sig in (signal.SIGINT, signal.SIGTERM):
        signal.signal(sig, lambda signum, _frame: child.send_signal(signum))
    return child.wait()


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
