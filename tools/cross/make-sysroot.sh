#!/usr/bin/env bash
# Builds a private Debian 12 sysroot for cross-compiling otslam for the Raspberry Pi, without
# touching the host's packages. `dpkg --add-architecture` cannot be used: Debian 12's OpenCV,
# yaml-cpp and glog/gflags -dev packages are not co-installable across architectures, and apt
# would remove host packages. Instead apt runs against its own state folder with an empty dpkg
# status, downloads the -dev packages and their whole dependency closure for the target
# architecture, and each .deb is unpacked with `dpkg-deb -x`. Package scripts never run, so the
# three things they would have done are repaired by hand (see repair_* below).
#
# The sysroot is cached outside the repository and keyed by the package list and the layout
# version below: a changed list rebuilds it, an unchanged one returns at once. The host tools
# (the cross compilers and qemu-user) are installed by tools/setup.sh --cross, called here.
#
# Usage: tools/cross/make-sysroot.sh arm64|armhf     prints the sysroot's path on the last line
#        tools/cross/make-sysroot.sh ARCH --resolve DEB
#            checks with the same private apt that DEB's Depends resolve on Debian 12 for ARCH
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)

arch=${1:-}
case "$arch" in
  arm64) triple=aarch64-linux-gnu ;;
  armhf) triple=arm-linux-gnueabihf ;;
  *) echo "usage: $0 arm64|armhf [--resolve DEB]" >&2; exit 2 ;;
esac

# What otslam's Pi build compiles and links against (no simulator: no Box2D, no OSMesa), and
# the fonts the core's page tests draw with. OpenCV's CMake config is only in libopencv-dev,
# which brings every module's -dev package (about 60 more packages than the four we use).
packages=(
  libc6-dev libstdc++-12-dev
  libeigen3-dev libopencv-dev libceres-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  libcairo2-dev fonts-dejavu-core
  libgpiod-dev libcamera-dev
  libgtest-dev libgmock-dev
)

cache=${XDG_CACHE_HOME:-$HOME/.cache}/otslam
root=$cache/sysroot-$arch
apt_dir=$cache/apt-$arch
apt_opts=(
  -o "APT::Architecture=$arch" -o "APT::Architectures::=$arch"
  -o APT::Install-Recommends=0 -o APT::Install-Suggests=0
  -o "Dir::State=$apt_dir/state" -o "Dir::State::status=$apt_dir/state/status"
  -o "Dir::Cache=$apt_dir" -o "Dir::Cache::archives=$apt_dir/archives"
  -o Debug::NoLocking=1 -o APT::Sandbox::User=root
)

if [[ "${2:-}" == "--resolve" ]]; then
  # The status file is empty: apt installs DEB as on a fresh system, with its whole closure.
  deb=$(realpath "${3:?--resolve needs a .deb}")
  apt-get "${apt_opts[@]}" -qq -s install "$deb" >"$apt_dir/resolve.txt"
  echo "resolve: $(basename "$deb") installs on Debian 12 $arch with" \
    "$(grep -c '^Inst ' "$apt_dir/resolve.txt") packages (from an empty system)"
  exit 0
fi

"$here/../setup.sh" --cross >&2
layout=3  # bump when what this script does to the unpacked packages changes
key=$(printf '%s\n' "$layout" "${packages[@]}" | sha256sum | cut -c1-16)
if [[ -f "$root/.otslam-sysroot" && "$(cat "$root/.otslam-sysroot")" == "$key" ]]; then
  echo "sysroot: $arch up to date ($root)" >&2
  echo "$root"
  exit 0
fi

echo "sysroot: building $arch in $root (downloads about 250 MB the first time)" >&2
start=$SECONDS
rm -rf "$root"
mkdir -p "$root" "$apt_dir/state/lists/partial" "$apt_dir/archives/partial"
: >"$apt_dir/state/status"
# The package lists are kept between builds and fetched again when a download fails (none yet,
# or the mirror has moved on); the .debs stay cached too.
fetch() { apt-get "${apt_opts[@]}" -qq -y --download-only install "${packages[@]}" >&2; }
fetch 2>/dev/null || { apt-get "${apt_opts[@]}" -qq update >&2 && fetch; }

# Unpack only what the current package set needs (the archive folder may hold older versions);
# against an empty archive folder, --print-uris names every .deb of the closure.
mkdir -p "$apt_dir/none/partial"
mapfile -t debs < <(apt-get "${apt_opts[@]}" -o "Dir::Cache::archives=$apt_dir/none" -qq \
  --print-uris -y install "${packages[@]}" | awk '{print $2}')
((${#debs[@]} > 0)) || { echo "sysroot: apt resolved no packages" >&2; exit 1; }
# Each package's shared-library metadata goes to the sysroot's DEBIAN/ so that dpkg-shlibdeps,
# pointed at the sysroot as a package build tree (-S), finds the target's libraries and the
# dependency each one implies (cmake/packaging.cmake).
mkdir -p "$root/DEBIAN"
for deb in "${debs[@]}"; do
  dpkg-deb --fsys-tarfile "$apt_dir/archives/$deb" \
    | tar -x -C "$root" --exclude=./usr/share/doc --exclude=./usr/share/man \
      --exclude=./usr/share/locale
  dpkg-deb -I "$apt_dir/archives/$deb" symbols >>"$root/DEBIAN/symbols" 2>/dev/null || true
  dpkg-deb -I "$apt_dir/archives/$deb" shlibs >>"$root/DEBIAN/shlibs" 2>/dev/null || true
done

# Repair 1: absolute symlinks (libfoo.so -> /usr/lib/<triple>/libfoo.so.1) point at the host;
# make them relative so they resolve inside the sysroot.
repair_symlinks() {
  local link target
  while IFS= read -r -d '' link; do
    target=$(readlink "$link")
    ln -sfn "$(realpath -m --relative-to="$(dirname "$link")" "$root$target")" "$link"
  done < <(find "$root" -type l -lname '/*' -print0)
}

# Repair 2: libblas.so(.3) and liblapack.so(.3) are made by update-alternatives at install
# time. Pick as it would, by priority: ATLAS (as on the host), then OpenBLAS, then the reference.
repair_alternatives() {
  local lib impl name dir=$root/usr/lib/$triple
  for lib in blas lapack; do
    for impl in atlas openblas-pthread "$lib"; do
      [[ -e "$dir/$impl/lib$lib.so.3" ]] || continue
      for name in "lib$lib.so.3" "lib$lib.so"; do
        if [[ -e "$dir/$impl/$name" ]]; then ln -sfn "$impl/$name" "$dir/$name"; fi
      done
      break
    done
  done
}

# Repair 3: Ceres's exported targets name the host-absolute paths of its libraries; with a
# sysroot they must be plain names the linker finds in the sysroot.
repair_ceres_targets() {
  local file
  for file in "$root"/usr/lib/"$triple"/cmake/Ceres/CeresTargets*.cmake; do
    sed -i -E "s#/usr/lib/$triple/lib([A-Za-z0-9_+-]+)\.so#\1#g" "$file"
  done
}

repair_symlinks
repair_alternatives
repair_ceres_targets
echo "$key" >"$root/.otslam-sysroot"
echo "sysroot: $arch ready in $((SECONDS - start)) s, $(du -sh "$root" | cut -f1) ($root)" >&2
echo "$root"
