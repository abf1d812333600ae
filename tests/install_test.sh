#!/usr/bin/env bash
# Installs the build into a fresh prefix, builds tests/consumer against it with
# find_package(ergc CONFIG REQUIRED) and pkg-config, runs both on a bundled
# mesh and checks the decoded genus; also that the package hands a consumer
# ergc's own include directory only.
#   install_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1
source=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix

cmake --install "$build" --prefix "$prefix" >/dev/null
for f in include/ergc/ergc.h include/ergc/version.h bin/ergc lib/cmake/ergc/ergcConfig.cmake \
  lib/cmake/ergc/ergcConfigVersion.cmake lib/pkgconfig/ergc.pc; do
  [[ -e $prefix/$f ]] || { echo "FAIL: $f not installed"; exit 1; }
done
ls "$prefix"/lib/libergc.so* >/dev/null
# libergc exports the public API and nothing else (ERGC_API, api/CMakeLists.txt):
# every defined dynamic symbol is a function in namespace ergc or a member of
# one of its types (CamelCase; the internal namespaces are lower case), or one
# the C++ runtime shares (std::).
symbols=$(nm -D --defined-only -C "$(readlink -f "$prefix/lib/libergc.so")" | cut -d' ' -f3-)
public='^(ergc::[a-z_]+(\[abi:cxx11\])?\(|ergc::[A-Z][A-Za-z]*::)'
runtime='^(std::|__gnu_cxx::|(typeinfo( name)?|vtable) for std::)'
unexpected=$(grep -vE "$public|$runtime" <<<"$symbols" || true)
if [[ -n $unexpected ]]; then
  echo "FAIL: libergc.so exports $(wc -l <<<"$unexpected") symbols outside the public API:"
  head -20 <<<"$unexpected"
  exit 1
fi
for name in 'ergc::encode(' 'ergc::decode(' 'ergc::check_mesh(' 'ergc::BoundingBox::diagonal() const' \
  'ergc::TopologyReport::defects' 'ergc::version()'; do
  grep -qF "$name" <<<"$symbols" || { echo "FAIL: libergc.so does not export $name"; exit 1; }
done
echo "libergc.so exports $(wc -l <<<"$symbols") symbols, all public"
# Only ergc's own headers are installed: no module header, no dependency.
if find "$prefix/include" -type f ! -path "$prefix/include/ergc/*" | grep -q .; then
  echo "FAIL: headers outside include/ergc installed"; exit 1
fi
if grep -rlE '#include [<"](CGAL|draco|tiny_gltf|core/|erg/|container/|decoder/|encoder/|formats/)' \
  "$prefix/include"; then
  echo "FAIL: a public header includes a private one"; exit 1
fi

cmake -S "$source/tests/consumer" -B "$work/consumer" -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_BUILD_TYPE=Release >"$work/configure.log"
includes=$(sed -n 's/^-- ergc::ergc includes: //p' "$work/configure.log")
links=$(sed -n 's/^-- ergc::ergc links: //p' "$work/configure.log")
[[ $includes == "$prefix/include" ]] || { echo "FAIL: ergc::ergc includes '$includes'"; exit 1; }
[[ $links == *NOTFOUND* || -z $links ]] || { echo "FAIL: ergc::ergc links '$links'"; exit 1; }
cmake --build "$work/consumer" >/dev/null
mesh=$source/samples/fertility.off  # genus 4
out=$("$work/consumer/consumer" "$mesh")
echo "find_package consumer: $out"
[[ $out == "genus 4 -> 4 ok "* ]] || { echo "FAIL: $out"; exit 1; }

# The same program through pkg-config, as a Makefile would build it.
if command -v pkg-config >/dev/null; then
  flags=$(PKG_CONFIG_PATH=$prefix/lib/pkgconfig pkg-config --cflags --libs ergc)
  # shellcheck disable=SC2086  # the flags are words
  c++ -O1 "$source/tests/consumer/main.cpp" $flags -Wl,-rpath,"$prefix/lib" -o "$work/pc_consumer"
  out=$("$work/pc_consumer" "$mesh")
  echo "pkg-config consumer: $out"
  [[ $out == "genus 4 -> 4 ok "* ]] || { echo "FAIL: $out"; exit 1; }
fi
# The installed program works from its prefix too.
"$prefix/bin/ergc" info "$mesh" --json | grep -q '"genus":4'
echo "PASS"
