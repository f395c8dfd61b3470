#!/bin/sh
# expect.sh CODE REGEX CMD...: run CMD, require exit status CODE and a line of
# its combined output matching the extended regular expression REGEX.
# Carriage returns are dropped first: a Windows program ends lines with \r\n.
code=$1; regex=$2; shift 2
out=$("$@" 2>&1); rc=$?
out=$(printf '%s\n' "$out" | tr -d '\r')
if [ "$rc" -ne "$code" ]; then
  printf 'exit status %s, expected %s; output:\n%s\n' "$rc" "$code" "$out"; exit 1
fi
if ! printf '%s\n' "$out" | grep -Eq -- "$regex"; then
  printf 'no line matches /%s/; output:\n%s\n' "$regex" "$out"; exit 1
fi
exit 0
