#!/usr/bin/env bash
# Creates an SROS2 keystore for the suite, laid out as `ros2 security create_keystore`
# and `create_enclave` lay theirs out, with the openssl command line:
#
#   launch_scripts/keystore.sh DIR [ENCLAVE ...]
#
# DIR/public/ca.cert.pem and DIR/private/ca.key.pem: one CA (prime256v1), both the
# identity CA and the permissions CA (as SROS2's default); DIR/enclaves/governance.p7s:
# the domain's rules, signed by the CA; and for each enclave (default: one per node,
# /rc/world /rc/decision /rc/planner /rc/evolver /rc/recorder) DIR/enclaves/ENCLAVE/
# with its identity (cert.pem, key.pem, subject CN=ENCLAVE), its permissions
# (permissions.xml, signed as permissions.p7s) and copies of the CA certificate and the
# governance. An enclave that exists is kept; the CA is made once. Use it with
# ROS_SECURITY_ENABLE=true ROS_SECURITY_STRATEGY=Enforce ROS_SECURITY_KEYSTORE=DIR and
# `--ros-args --enclave ENCLAVE` (launch_scripts/suite.sh --secure does all of it).
#
# The governance admits only authenticated participants with valid permissions
# (join access control) and encrypts every RTPS message (rtps_protection_kind ENCRYPT),
# discovery, liveliness and every topic's submessages (metadata) included. Payload
# protection (data_protection_kind SIGN or ENCRYPT, SROS2's default) is NONE: with it,
# RustDDS 0.15.1 failed to decode the samples of some writers ("The ring crypto library
# gives 'Unspecified' error") and no episode ran; the payloads travel inside the
# encrypted messages anyway (docs/reliability.md). The permissions let an enclave publish and subscribe to
# every topic, request and reply on every service, on domains 0 to 232: who holds
# credentials may do what any suite node does (per-topic grants are not made).
set -euo pipefail

if [ $# -lt 1 ] || [ "${1:-}" = "-h" ] || [ "${1:-}" = "--help" ]; then
    sed -n '2,25p' "$0" | sed 's/^# \{0,1\}//'
    exit 2
fi
command -v openssl >/dev/null || { echo "keystore.sh: openssl is needed (Debian: apt-get install openssl)" >&2; exit 1; }
dir=$1
shift
enclaves=("$@")
if [ ${#enclaves[@]} -eq 0 ]; then
    enclaves=(/rc/world /rc/decision /rc/planner /rc/evolver /rc/recorder)
fi
for e in "${enclaves[@]}"; do
    case "$e" in
        /*) ;;
        *) echo "keystore.sh: enclave $e must be absolute (start with /)" >&2; exit 2 ;;
    esac
done

mkdir -p "$dir/public" "$dir/private" "$dir/enclaves"
ca_cert="$dir/public/ca.cert.pem"
ca_key="$dir/private/ca.key.pem"
if [ ! -f "$ca_cert" ]; then
    echo "keystore.sh: creating the CA in $dir"
    openssl ecparam -name prime256v1 -genkey -noout -out "$ca_key" 2>/dev/null
    openssl req -x509 -new -key "$ca_key" -out "$ca_cert" -days 3650 -sha256 \
        -subj "/CN=rc_keystore_ca" 2>/dev/null
    chmod 600 "$ca_key"
fi
for role in identity_ca permissions_ca; do
    ln -sf ca.cert.pem "$dir/public/$role.cert.pem"
    ln -sf ca.key.pem "$dir/private/$role.key.pem"
done

sign() { # IN OUT: S/MIME, signed by the CA, as SROS2 signs its documents
    openssl smime -sign -text -in "$1" -out "$2" -signer "$ca_cert" -inkey "$ca_key" 2>/dev/null
}

governance="$dir/enclaves/governance.xml"
if [ ! -f "$dir/enclaves/governance.p7s" ]; then
    cat > "$governance" <<'EOF'
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains>
        <id_range><min>0</min><max>232</max></id_range>
      </domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>ENCRYPT</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>NONE</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
EOF
    sign "$governance" "$dir/enclaves/governance.p7s"
fi

for e in "${enclaves[@]}"; do
    out="$dir/enclaves${e}"
    if [ -f "$out/permissions.p7s" ]; then
        continue
    fi
    echo "keystore.sh: creating enclave $e"
    mkdir -p "$out"
    openssl ecparam -name prime256v1 -genkey -noout -out "$out/key.pem.ec" 2>/dev/null
    openssl pkcs8 -topk8 -nocrypt -in "$out/key.pem.ec" -out "$out/key.pem"
    rm "$out/key.pem.ec"
    chmod 600 "$out/key.pem"
    # (openssl's -subj separates fields with '/': the enclave's own are escaped)
    openssl req -new -key "$out/key.pem" -out "$out/req.pem" -subj "/CN=${e//\//\\/}" 2>/dev/null
    openssl x509 -req -in "$out/req.pem" -CA "$ca_cert" -CAkey "$ca_key" -days 3650 \
        -sha256 -set_serial "0x$(openssl rand -hex 8)" -out "$out/cert.pem" 2>/dev/null
    rm "$out/req.pem"
    cat > "$out/permissions.xml" <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="$e">
      <subject_name>CN=$e</subject_name>
      <validity>
        <not_before>$(date -u +%Y-%m-%dT%H:%M:%S)</not_before>
        <not_after>$(date -u -d '+10 years' +%Y-%m-%dT%H:%M:%S)</not_after>
      </validity>
      <allow_rule>
        <domains>
          <id_range><min>0</min><max>232</max></id_range>
        </domains>
        <publish>
          <topics><topic>rt/*</topic><topic>rq/*</topic><topic>rr/*</topic><topic>ros_discovery_info</topic></topics>
        </publish>
        <subscribe>
          <topics><topic>rt/*</topic><topic>rq/*</topic><topic>rr/*</topic><topic>ros_discovery_info</topic></topics>
        </subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
EOF
    sign "$out/permissions.xml" "$out/permissions.p7s"
    cp "$dir/enclaves/governance.p7s" "$out/governance.p7s"
    cp "$ca_cert" "$out/identity_ca.cert.pem"
    cp "$ca_cert" "$out/permissions_ca.cert.pem"
done
echo "keystore.sh: $dir holds enclaves ${enclaves[*]}"
