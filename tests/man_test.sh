#!/usr/bin/env bash
# The man pages render without a warning, and every long option that a command's --help
# lists appears in scriptmotion(1).
# Usage: man_test.sh SCRIPTMOTION SOURCE_DIR
set -euo pipefail
cli="$1" source="$2"
for page in "$source/man/scriptmotion.1" "$source/man/scriptmotion-spec.5"; do
    warnings="$(groff -man -ww -z -t "$page" 2>&1)"
    [ -z "$warnings" ] || { echo "$page: groff warnings:"; echo "$warnings"; exit 1; }
done
# The man page's text, with groff's escaped hyphens made plain.
text="$(sed 's/\\-/-/g' "$source/man/scriptmotion.1")"
missing=0
commands="$("$cli" --help | sed -n '/^Subcommands:/,$p' | awk 'NR > 1 && NF {print $1}')"
for command in "" $commands; do
    for option in $("$cli" $command --help | grep -oE -- '--[a-z][a-z0-9-]*' | sort -u); do
        if ! grep -qF -- "$option" <<<"$text"; then
            echo "scriptmotion(1) does not document ${command:-the top-level} option $option"
            missing=1
        fi
    done
    if [ -n "$command" ] && ! grep -qE "^\.SS \"?$command" <<<"$text"; then
        echo "scriptmotion(1) has no section for the command $command"
        missing=1
    fi
done
[ "$missing" = 0 ]
echo "man pages: render cleanly; every --help option documented (commands:" $commands ")"
