#!/usr/bin/env bash
# Install the system libraries braille-sim uses (ngspice, liblouis, brltty and python3-brlapi),
# where we may; name them where we may not. On a laptop a missing library is a note (its tests skip, saying why); under
# CI=true it is an error (exit 1): CI must have them, and the tests fail rather than skip.
set -u
missing() {
    need=()
    ldconfig -p 2>/dev/null | grep -q 'libngspice\.so' || need+=(libngspice0)
    # liblouis, the standard braille translator, for translate/type --grade 2 and --table
    ldconfig -p 2>/dev/null | grep -q 'liblouis\.so' || need+=(liblouis20)
    [ -d /usr/share/liblouis/tables ] || need+=(liblouis-data)
    # BRLTTY and its BrlAPI Python bindings, for `braille-sim serve` (the display BRLTTY drives)
    command -v brltty >/dev/null || [ -x /usr/sbin/brltty ] || need+=(brltty)
    compgen -G '/usr/lib/python3/dist-packages/brlapi*.so' >/dev/null || need+=(python3-brlapi)
}
ci=false
[ "${CI:-}" = true ] && ci=true
missing
[ ${#need[@]} -eq 0 ] && exit 0
if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null; then
    echo "installing system packages: ${need[*]}"
    (apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${need[@]}") >/dev/null
    missing
    [ ${#need[@]} -eq 0 ] && exit 0
    if $ci; then
        echo "error: CI=true and could not install ${need[*]}" >&2
        exit 1
    fi
    echo "warning: could not install ${need[*]}; the tests that need it will be skipped"
else
    if $ci; then
        echo "error: CI=true and ${need[*]} missing, and this is not a root shell with apt-get" \
             "to install them (Debian: sudo apt-get install ${need[*]})" >&2
        exit 1
    fi
    echo "note: please install ${need[*]} (Debian: sudo apt-get install ${need[*]}); the tests that need it will be skipped"
fi
exit 0
