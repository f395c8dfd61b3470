#!/bin/sh
# Exported symbols of the libraries are exactly the public API.
# usage: check_symbols.sh NM HEADER STATIC.a SHARED.so HOOKS.a [OBJDUMP]
#   STATIC.a  every defined global symbol starts with psxgte_ (internal ones
#             psxgte_i_, hidden); every API function but psxgte_set_hooks
#             (present only with hooks compiled in) is defined.
#   SHARED.so the dynamic symbol table holds API functions only.
#   HOOKS.a   as STATIC.a, and psxgte_set_hooks is defined.
# A Windows DLL (SHARED.dll) has no dynamic symbol table: its export table
# is read with OBJDUMP -p instead.
set -eu
nm=$1 header=$2 static=$3 shared=$4 hooks=$5 objdump=${6:-}
tmp=${TMPDIR:-/tmp}/psxgte-symbols.$$
trap 'rm -f "$tmp".*' EXIT
status=0

# Names declared PSXGTE_API in the header (the name is the word before "(").
tr '\n' ' ' < "$header" | sed 's/;/;\n/g' | grep 'PSXGTE_API' |
    sed -n 's/.*[ *]\(psxgte_[a-z0-9_]*\)(.*/\1/p' | sort -u > "$tmp.api"
grep -v '^psxgte_set_hooks$' "$tmp.api" > "$tmp.required"
[ -s "$tmp.required" ] || { echo "no PSXGTE_API functions found in $header"; exit 1; }

# Defined global symbols; sanitizer and compiler runtime helpers excluded
# (i686 GCC's PIC helpers __x86.get_pc_thunk.* are hidden, one per object).
defined() {
    "$nm" "$@" | awk 'NF >= 3 && $2 ~ /^[TDBRVWGS]$/ { print $3 }' |
        grep -v -E '^(__asan|___asan|__odr_asan|__ubsan|__sanitizer|__sancov|__x86\.get_pc_thunk\.|_init$|_fini$)' |
        sort -u || true
}

check_static() { # LIB REQUIRED-LIST
    defined "$1" > "$tmp.syms"
    bad=$(grep -v '^psxgte_' "$tmp.syms" || true)
    if [ -n "$bad" ]; then echo "$1: symbols outside the psxgte_ prefix:"; echo "$bad"; status=1; fi
    odd=$(grep '^psxgte_' "$tmp.syms" | grep -v '^psxgte_i_' | grep -v -x -f "$tmp.api" || true)
    if [ -n "$odd" ]; then echo "$1: public-looking symbols not in the header:"; echo "$odd"; status=1; fi
    missing=$(grep -v -x -f "$tmp.syms" "$2" || true)
    if [ -n "$missing" ]; then echo "$1: API functions not defined:"; echo "$missing"; status=1; fi
}

check_static "$static" "$tmp.required"
check_static "$hooks" "$tmp.api"

case $shared in
*.dll)
    [ -n "$objdump" ] || { echo "$shared: a DLL needs OBJDUMP to read its exports"; exit 1; }
    # export table rows: "	[   3] psxgte_execute"
    "$objdump" -p "$shared" | sed -n 's/^[[:space:]]*\[ *[0-9][0-9]*\] \([A-Za-z_][A-Za-z0-9_]*\)$/\1/p' |
        sort -u > "$tmp.dyn" ;;
*)
    defined -D --defined-only "$shared" > "$tmp.dyn" ;;
esac
extra=$(grep -v -x -f "$tmp.api" "$tmp.dyn" || true)
if [ -n "$extra" ]; then echo "$shared: exports beyond the API:"; echo "$extra"; status=1; fi
missing=$(grep -v -x -f "$tmp.dyn" "$tmp.required" || true)
if [ -n "$missing" ]; then echo "$shared: API functions not exported:"; echo "$missing"; status=1; fi

[ $status -eq 0 ] && echo "symbols ok: $(wc -l < "$tmp.required") API functions, nothing else exported"
exit $status
