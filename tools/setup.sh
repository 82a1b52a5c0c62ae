#!/usr/bin/env bash
# Idempotent set-up: CVODE and KLU (Debian's libsundials-dev and libsuitesparse-dev) and the
# project's virtual environment.
set -euo pipefail
cd "$(dirname "$0")/.."

# have_static HEADER LIBRARY: the header and the static library are installed
have_static() {
    [ -f "$1" ] || return 1
    for lib in /usr/lib/*/"$2" /usr/lib/"$2" /usr/local/lib/"$2"; do
        [ -f "$lib" ] && return 0
    done
    return 1
}

if ! have_static /usr/include/cvode/cvode.h libsundials_cvode.a || ! have_static /usr/include/suitesparse/klu.h libklu.a; then
    if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null; then
        echo "setup: installing libsundials-dev (CVODE) and libsuitesparse-dev (KLU) with apt-get"
        apt-get update -qq
        DEBIAN_FRONTEND=noninteractive apt-get install -y -qq libsundials-dev libsuitesparse-dev >/dev/null
    else
        echo "setup: CVODE or KLU is missing. Install Debian's libsundials-dev (SUNDIALS 6.x static libraries)" >&2
        echo "       and libsuitesparse-dev (KLU): sudo apt-get install libsundials-dev libsuitesparse-dev" >&2
        exit 1
    fi
fi
command -v gcc >/dev/null || { echo "setup: gcc is missing (apt-get install gcc)" >&2; exit 1; }

if [ ! -x .venv/bin/python ]; then
    python3 -m venv .venv
fi
.venv/bin/python -m pip install -q --upgrade pip >/dev/null
.venv/bin/python -m pip install -q -e '.[test]'
touch .venv/.installed
