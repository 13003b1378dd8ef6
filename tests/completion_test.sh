#!/usr/bin/env bash
# Sources the bash completion and checks that it completes commands, options, formats,
# columns and spec files.
set -euo pipefail
source "$1/scripts/completion/scriptmotion.bash"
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
expect "$(complete_line scriptmotion eval spec.yaml --columns t,p)" "t,px t,py t,pz"
expect "$(complete_line scriptmotion eval spec.yaml --velocity "")" "exact step"
expect "$(complete_line scriptmotion eval spec.yaml --outside c)" "clamp"
expect "$(complete_line scriptmotion eval spec.yaml --ou)" "--outside --output"
expect "$(complete_line scriptmotion eval spec.yaml --length-unit m)" "m mm"
expect "$(complete_line scriptmotion eval spec.yaml --len)" "--length-unit"
expect "$(complete_line scriptmotion validate spec.yaml --se)" "--set"
expect "$(complete_line scriptmotion info spec.yaml --set "")" ""
cd "$1/specs/examples"
expect "$(complete_line scriptmotion validate 01_)" "01_simple_constant_speed.yaml"
echo "bash completion: ok"
