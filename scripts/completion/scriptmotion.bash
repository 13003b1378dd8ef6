# bash completion for scriptmotion: commands, options, formats, columns (and groups) and spec files.
# Installed as share/bash-completion/completions/scriptmotion; or: source this file.

_scriptmotion() {
    local cur prev command i
    cur="${COMP_WORDS[COMP_CWORD]}"
    prev="${COMP_WORDS[COMP_CWORD-1]}"
    command=""
    for ((i = 1; i < COMP_CWORD; i++)); do
        case "${COMP_WORDS[i]}" in
            eval|validate|diff|info|plot|plan) command="${COMP_WORDS[i]}"; break ;;
        esac
    done
    if [ -z "$command" ]; then
        COMPREPLY=($(compgen -W "eval validate diff info plot plan --help --version" -- "$cur"))
        return
    fi
    case "$prev" in
        --format) COMPREPLY=($(compgen -W "csv tsv json jsonl npy gltf glb usda" -- "$cur")); return ;;
        --interpolation) COMPREPLY=($(compgen -W "cubic linear" -- "$cur")); return ;;
        --view) COMPREPLY=($(compgen -W "auto xy xz yz iso" -- "$cur")); return ;;
        --up) COMPREPLY=($(compgen -W "y z" -- "$cur")); return ;;
        --velocity) COMPREPLY=($(compgen -W "exact step" -- "$cur")); return ;;
        --outside) COMPREPLY=($(compgen -W "error clamp" -- "$cur")); return ;;
        --frame) COMPREPLY=($(compgen -W "world parent" -- "$cur")); return ;;
        --length-unit) COMPREPLY=($(compgen -W "m cm mm in ft" -- "$cur")); return ;;
        --columns)
            local columns="t px py pz vx vy vz ax ay az qw qx qy qz wx wy wz alphax alphay alphaz s u speed p v a q w alpha"
            local prefix="${cur%"${cur##*,}"}"
            COMPREPLY=($(compgen -P "$prefix" -W "$columns" -- "${cur##*,}"))
            compopt -o nospace 2>/dev/null
            return ;;
        -o|--output|--times) COMPREPLY=($(compgen -f -- "$cur")); return ;;
        --set|--dt|--rate|--samples|--at|--from|--to|--step|--body|--precision|--max-samples|--abs|--rel|--tolerance|--mesh-size|--scale-v|--scale-a)
            return ;;
    esac
    if [[ "$cur" == -* ]]; then
        local options
        case "$command" in
            eval) options="--set --dt --rate --samples --at --times --from --to --format --columns --precision --body-frame --body --frame --length-unit --velocity --step --outside -o --output --max-samples --interpolation --tolerance --mesh-size --no-mesh --path-line --up --progress --no-progress --verbose --help" ;;
            validate) options="--set --help" ;;
            diff) options="--abs --rel --columns --help" ;;
            info) options="--set --json --max-speed --max-accel --max-angular-speed --max-angular-accel --progress --no-progress --help" ;;
            plan) options="-o --output --help" ;;
            plot) options="--set -o --output --body --dt --view --scale-v --scale-a --max-speed --max-accel --from --to --help" ;;
        esac
        COMPREPLY=($(compgen -W "$options" -- "$cur"))
        return
    fi
    if [ "$command" = diff ]; then
        COMPREPLY=($(compgen -f -- "$cur"))
    else
        local f
        for f in $(compgen -f -- "$cur"); do
            if [ -d "$f" ] || [[ "$f" == *.yaml || "$f" == *.yml ]] || [ "$f" = - ]; then COMPREPLY+=("$f"); fi
        done
    fi
}
complete -F _scriptmotion scriptmotion
