# bash completion for ogsgg. Commands, subcommands and options are read from the program's own
# --help at completion time (the launcher starts in milliseconds), so they never drift from the CLI.
# Installed as /usr/share/bash-completion/completions/ogsgg; to try it from a build: source this file.

_ogsgg_help_section() {
  # $1: section title ("Commands:" or "Subcommands:" or "Options:"); the rest: the command line to ask.
  local section=$1; shift
  "$@" --help 2>/dev/null | awk -v s="$section" '
    $0 == s { on = 1; next }
    on && /^[^ ]/ { on = 0 }
    on && /^  [^ ]/ { print $1 }'
}

_ogsgg() {
  local cur=${COMP_WORDS[COMP_CWORD]} prog=${COMP_WORDS[0]}
  local -a path=()
  local i w
  # The command (and subcommand) typed so far: the leading words that are not options.
  for ((i = 1; i < COMP_CWORD; i++)); do
    w=${COMP_WORDS[i]}
    [[ $w == -* ]] && break
    if [[ ${#path[@]} -eq 0 ]] || _ogsgg_help_section "Subcommands:" "$prog" "${path[@]}" | grep -qx -- "$w"; then
      path+=("$w")
    else
      break
    fi
  done
  if [[ $cur == -* ]]; then
    local opts
    opts=$(_ogsgg_help_section "Options:" "$prog" "${path[@]}" | tr ',' '\n' | grep -- '^-')
    mapfile -t COMPREPLY < <(compgen -W "$opts" -- "$cur")
    return
  fi
  if [[ ${#path[@]} -eq 0 ]]; then
    mapfile -t COMPREPLY < <(compgen -W "$(_ogsgg_help_section "Commands:" "$prog")" -- "$cur")
    return
  fi
  local subs
  subs=$(_ogsgg_help_section "Subcommands:" "$prog" "${path[@]}")
  if [[ -n $subs && $i -eq $COMP_CWORD && ${#path[@]} -eq $((COMP_CWORD - 1)) ]]; then
    mapfile -t COMPREPLY < <(compgen -W "$subs" -- "$cur")
    return
  fi
  mapfile -t COMPREPLY < <(compgen -f -- "$cur")
  compopt -o filenames 2>/dev/null
}
complete -F _ogsgg ogsgg
