#!/bin/sh
# with_fixture_driver.sh DRIVER COMMAND [ARGS...]: runs COMMAND with OpenNI2 loading the project's fixture
# driver (DRIVER, the built libamb_fixture.so) and OpenNI2's own file driver, without changing the system.
#
# OpenNI2 reads its driver repository from /etc/openni2/OpenNI.ini. In a private mount namespace (its own
# for COMMAND alone) that file is covered by one whose Repository is a temporary folder holding links to
# the two drivers. Needs unshare(1): as root a mount namespace, otherwise a user namespace as well.
set -eu

if [ $# -lt 2 ]; then
    echo "usage: with_fixture_driver.sh DRIVER COMMAND [ARGS...]" >&2
    exit 2
fi
driver=$(realpath "$1")
shift
system_ini=/etc/openni2/OpenNI.ini
if [ ! -f "$driver" ]; then
    echo "with_fixture_driver.sh: the driver $driver does not exist (build it first)" >&2
    exit 2
fi
if [ ! -f "$system_ini" ]; then
    echo "with_fixture_driver.sh: $system_ini is missing: is OpenNI2 (libopenni2-0) installed?" >&2
    exit 2
fi
onifile=
for folder in /usr/lib/*/OpenNI2/Drivers /usr/lib/OpenNI2/Drivers /usr/local/lib/OpenNI2/Drivers; do
    if [ -e "$folder/libOniFile.so" ]; then onifile="$folder/libOniFile.so"; break; fi
done
if [ -z "$onifile" ]; then
    echo "with_fixture_driver.sh: OpenNI2's file driver libOniFile.so was not found" >&2
    exit 2
fi

private=$(mktemp -d)
trap 'rm -rf "$private"' EXIT
mkdir "$private/drivers"
# Upstream OpenNI2 loads lib*.so from the repository, Debian's lib*.so.0: each finds one set of names.
for suffix in so so.0; do
    ln -s "$driver" "$private/drivers/libamb_fixture.$suffix"
    ln -s "$onifile" "$private/drivers/libOniFile.$suffix"
done
cat > "$private/OpenNI.ini" <<INI
[Log]
Verbosity=3
LogToConsole=0
LogToFile=0

[Drivers]
Repository=$private/drivers
INI

if [ "$(id -u)" -eq 0 ]; then namespace="unshare --mount"; else namespace="unshare --map-root-user --mount"; fi
status=0
$namespace sh -c 'mount --bind "$1" "$2" && shift 2 && exec "$@"' sh "$private/OpenNI.ini" "$system_ini" "$@" ||
    status=$?
exit $status
