#!/usr/bin/env bash
# Install the system libraries braille-sim uses (ngspice, liblouis), where we may; name them
# where we may not.
set -u
need=()
ldconfig -p 2>/dev/null | grep -q 'libngspice\.so' || need+=(libngspice0)
# liblouis, the standard braille translator, for translate/type --grade 2 and --table
ldconfig -p 2>/dev/null | grep -q 'liblouis\.so' || need+=(liblouis20)
[ -d /usr/share/liblouis/tables ] || need+=(liblouis-data)
[ ${#need[@]} -eq 0 ] && exit 0
if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null; then
    echo "installing system packages: ${need[*]}"
    (apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${need[@]}") >/dev/null \
        || echo "warning: could not install ${need[*]}; the tests that need it will be skipped"
else
    echo "note: please install ${need[*]} (Debian: sudo apt-get install ${need[*]}); the tests that need it will be skipped"
fi
exit 0
