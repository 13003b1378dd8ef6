#!/usr/bin/env bash
# Sources the bash completion and checks that it completes commands, options, formats,
# columns and spec files, and every long option that a command's --help lists.
# Usage: completion_test.sh SOURCE_DIR SCRIPTMOTION
set -euo pipefail
source "$1/scripts/completion/scriptmotion.bash"
cli="$2"
complete_line() {  # complete_line WORD... : completes the last word
    COMP_WORDS=("$@")
    COMP_CWORD=$((${#COMP_WORDS[@]} - 1))
    COMPREPLY=()
    _scriptmotion
    echo "${COMPREPLY[*]}"
}
expect() {
    local got="$1" want="$2"
    [ "$got" = "$want" ] || { echo "completion: got '$got', expected '$want'"; exit 1; }
}
expect "$(complete_line scriptmotion ev)" "eval"
expect "$(complete_line scriptmotion eval spec.yaml --for)" "--format"
expect "$(complete_line scriptmotion eval spec.yaml --format j)" "json jsonl"
expect "$(complete_line scriptmotion eval spec.yaml --columns t,p)" "t,px t,py t,pz t,p"
expect "$(complete_line scriptmotion eval spec.yaml --columns t,al)" "t,alphax t,alphay t,alphaz t,alpha"
expect "$(complete_line scriptmotion diff a.csv b.csv --columns q)" "qw qx qy qz q"
expect "$(complete_line scriptmotion eval spec.yaml --verb)" "--verbose"
expect "$(complete_line scriptmotion eval spec.yaml --no-p)" "--no-progress"
expect "$(complete_line scriptmotion info spec.yaml --pro)" "--progress"
expect "$(complete_line scriptmotion eval spec.yaml --velocity "")" "exact step"
expect "$(complete_line scriptmotion eval spec.yaml --outside c)" "clamp"
expect "$(complete_line scriptmotion eval spec.yaml --ou)" "--outside --output"
expect "$(complete_line scriptmotion eval spec.yaml --length-unit m)" "m mm"
expect "$(complete_line scriptmotion eval spec.yaml --len)" "--length-unit"
expect "$(complete_line scriptmotion validate spec.yaml --se)" "--set"
expect "$(complete_line scriptmotion info spec.yaml --set "")" ""
# Every long option of every command's --help (the option lines: "  --x" or "  -o,--output").
missing=0
commands="$("$cli" --help | sed -n '/^Subcommands:/,$p' | awk 'NR > 1 && NF {print $1}')"
[ -n "$commands" ] || { echo "completion: no commands in $cli --help"; exit 1; }
for command in "" $commands; do
    for option in $("$cli" $command --help | sed -nE 's/^  (-[a-zA-Z],)?(--[a-z][a-z0-9-]*).*/\2/p'); do
        words=" $(complete_line scriptmotion $command ${command:+spec.yaml} "$option") "
        if [[ "$words" != *" $option "* ]]; then
            echo "completion: ${command:-the top level} does not complete $option (got:$words)"
            missing=1
        fi
    done
done
[ "$missing" = 0 ]
cd "$1/specs/examples"
expect "$(complete_line scriptmotion validate 01_)" "01_simple_constant_speed.yaml"
echo "bash completion: ok"
