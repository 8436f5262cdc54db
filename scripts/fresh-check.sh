#!/usr/bin/env bash
# Proves the README's two commands on a fresh Debian 12 machine: makes a
# minimal bookworm root with debootstrap (plus git, ca-certificates and sudo),
# clones this checkout's HEAD into it, and runs the two commands there exactly
# as the README gives them (the test command installs the test-only
# packages). Then, in the same root, the checks a user does not run: the
# sanitizer build and its tests, and each fuzz target for a bounded time. Prints each command's exit code, the test
# summaries and the time of each part; exits non-zero when any command fails.
# This is CI's test run (.ci/run). Needs root and Debian's debootstrap.
#
# The root reaches only the Debian mirror the host's apt uses. Between runs
# only downloaded packages are kept (debootstrap's and apt's caches, in
# $FEATC_FRESH_CACHE): the root itself and every build are made anew.
set -euo pipefail

repo="$(git -C "$(dirname "$0")/.." rev-parse --show-toplevel)"
work="${FEATC_FRESH_DIR:-$repo/build-fresh}"
cache="${FEATC_FRESH_CACHE:-/var/cache/featc-fresh}"
root="$work/root"

readme_main='bash scripts/build.sh && build/cli/featc run examples/bed.feat --view analysis'
readme_tests='bash scripts/test.sh'
# Seconds each fuzz target runs for.
fuzz_seconds=60
checks="bash scripts/setup.sh --tests && bash scripts/sanitize.sh && bash scripts/fuzz.sh $fuzz_seconds"

die() { echo "fresh-check: $*" >&2; exit 2; }

[ "$(id -u)" -eq 0 ] || die "must run as root (it makes a chroot)"
command -v debootstrap >/dev/null || die "needs Debian's debootstrap (apt-get install debootstrap)"

# The README must still say what this script runs; otherwise it proves nothing.
for command in "$readme_main" "$readme_tests"; do
  grep -qxF "$command" "$repo/README.md" || die "README.md no longer gives: $command"
done

# The URI the host's apt uses for a suite, from deb822 .sources files or
# one-line sources.list entries.
apt_uri_for_suite() {
  local suite="$1"
  shopt -s nullglob
  local file
  for file in /etc/apt/sources.list.d/*.sources; do
    awk -v suite="$suite" '
      /^[[:space:]]*$/ { if (found) print uri; uri = ""; found = 0; next }
      /^URIs:/ { uri = $2 }
      /^Suites:/ { for (i = 2; i <= NF; i++) if ($i == suite) found = 1 }
      END { if (found) print uri }' "$file"
  done
  for file in /etc/apt/sources.list /etc/apt/sources.list.d/*.list; do
    [ -f "$file" ] || continue
    awk -v suite="$suite" '$1 == "deb" {
        i = 2; if ($i ~ /^\[/) { while ($i !~ /\]$/) i++; i++ }
        if ($(i + 1) == suite) print $i }' "$file"
  done
}

mirror="$(apt_uri_for_suite bookworm | head -n1)"
security="$(apt_uri_for_suite bookworm-security | head -n1)"
[ -n "$mirror" ] || die "no Debian bookworm mirror in the host's apt sources"

unmount_root() {
  local mount
  # Deepest first, so that nested mounts (dev/pts under dev) go before their parents.
  for mount in $(awk -v root="$root" 'index($2, root) == 1 { print $2 }' /proc/mounts | sort -r); do
    umount -l "$mount" 2>/dev/null || true
  done
}
trap unmount_root EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

SECONDS=0
unmount_root
! grep -qF " $root/" /proc/mounts || die "could not unmount the old root's mounts under $root"
rm -rf "$root"
mkdir -p "$work" "$cache/debootstrap" "$cache/apt"
echo "fresh-check: debootstrap bookworm from $mirror"
debootstrap --variant=minbase --include=git,ca-certificates,sudo \
  --cache-dir="$cache/debootstrap" bookworm "$root" "$mirror" >"$work/debootstrap.log" 2>&1 ||
  { tail -n 20 "$work/debootstrap.log"; die "debootstrap failed (log: $work/debootstrap.log)"; }

{
  echo "deb $mirror bookworm main"
  echo "deb $mirror bookworm-updates main"
  [ -z "$security" ] || echo "deb $security bookworm-security main"
} >"$root/etc/apt/sources.list"
cp /etc/resolv.conf "$root/etc/resolv.conf"

mount -t proc proc "$root/proc"
mount -t sysfs sysfs "$root/sys"
mount --rbind /dev "$root/dev"
mount --make-rslave "$root/dev"
mount --bind "$cache/apt" "$root/var/cache/apt/archives"

git clone --quiet "$repo" "$root/root/featc"
commit="$(git -C "$root/root/featc" describe --always)"
[ -z "$(git -C "$repo" status --porcelain --untracked-files=no)" ] ||
  echo "fresh-check: note: uncommitted changes in $repo are not part of the check"
root_seconds=$SECONDS
echo "fresh-check: root ready in ${root_seconds} s; featc at $commit"

# Runs one command in the root, as root at a login shell would, with only
# CI's flag carried over from the host's environment.
run_in_root() {
  chroot "$root" /usr/bin/env -i HOME=/root TERM=dumb LANG=C.UTF-8 CI="${CI:-}" \
    PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
    bash -c "cd /root/featc && $1"
}

# The seconds of the last "WHAT ... in N s" line that a script printed.
seconds_of() { sed -n "s|^$1.* in \([0-9]*\) s$|\1|p" "$2" | tail -n1; }

echo "fresh-check: \$ $readme_main"
SECONDS=0
main_rc=0
run_in_root "$readme_main" 2>&1 | tee "$work/main.log" || main_rc=$?
main_seconds=$SECONDS

echo "fresh-check: \$ $readme_tests"
SECONDS=0
tests_rc=0
run_in_root "$readme_tests" 2>&1 | tee "$work/tests.log" || tests_rc=$?
tests_seconds=$SECONDS

echo "fresh-check: \$ $checks"
SECONDS=0
checks_rc=0
run_in_root "$checks" 2>&1 | tee "$work/checks.log" || checks_rc=$?
checks_seconds=$SECONDS

summary_of() { grep -E 'tests passed|tests failed' "$1" | tail -n1 || true; }
summary="$(summary_of "$work/tests.log")"
sanitized="$(summary_of "$work/checks.log")"
echo
echo "fresh-check: featc $commit on a fresh Debian 12 root"
echo "  root (debootstrap, clone):   ${root_seconds} s"
echo "  set-up (apt):                $(seconds_of 'setup: installed' "$work/main.log") s"
echo "  build:                       $(seconds_of 'build: build/ up to date' "$work/main.log") s"
echo "  README main command:         exit ${main_rc}, ${main_seconds} s"
echo "  README test command:         exit ${tests_rc}, ${tests_seconds} s: ${summary:-no test summary}"
echo "  test packages (apt):         $(seconds_of 'setup: installed' "$work/tests.log") s"
echo "  sanitizer build:             $(seconds_of 'sanitize: build-asan/ up to date' "$work/checks.log") s"
echo "  sanitizer tests:             $(seconds_of 'sanitize: tests run' "$work/checks.log") s: ${sanitized:-no test summary}"
echo "  fuzz build:                  $(seconds_of 'fuzz: fuzz-build/ up to date' "$work/checks.log") s"
echo "  fuzzing, ${fuzz_seconds} s a target:    $(seconds_of 'fuzz: .* targets fuzzed' "$work/checks.log") s"
sed -n 's/^fuzz: \(fuzz_[a-z_]*: .*\)/    \1/p' "$work/checks.log"
echo "  checks:                      exit ${checks_rc}, ${checks_seconds} s"
echo "  logs:                        $work/{debootstrap,main,tests,checks}.log"
[ "$main_rc" -eq 0 ] && [ "$tests_rc" -eq 0 ] && [ "$checks_rc" -eq 0 ]
