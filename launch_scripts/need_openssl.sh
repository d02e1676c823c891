# Sourced by launch_scripts/suite.sh and tests/run.sh: DDS Security (rc_ros's default
# `security` feature) builds against the system's OpenSSL (libssl-dev, found by
# pkg-config), and launch_scripts/keystore.sh runs the openssl command. Installs them
# with apt-get when missing (as root), else says what to install.
if ! pkg-config --exists openssl 2>/dev/null || ! command -v openssl >/dev/null; then
    if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null; then
        echo "== installing libssl-dev, pkg-config and openssl (for DDS Security)"
        apt-get update -qq && apt-get install -y -qq libssl-dev pkg-config openssl
    else
        echo "the build needs OpenSSL's headers and pkg-config (Debian: sudo apt-get install libssl-dev pkg-config openssl)" >&2
        exit 1
    fi
fi
