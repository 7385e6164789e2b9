# Writes the bash completion of gaitlab-cli from its --help texts, so that it completes what
# the program accepts and cannot drift from it:
#   cmake -DPROGRAM=gaitlab-cli -DOUTPUT=file -P bashcompletion.cmake
# Commands come from "gaitlab-cli --help" (section Commands), each command's options from
# "gaitlab-cli COMMAND --help" (section Options). An option's value completes to the
# alternatives of its placeholder (plm|snm) or of its text (wave|transition|tripod), to file
# names for a FILE placeholder, and to the hyperparameter keys for --set KEY=VALUE.
cmake_minimum_required(VERSION 3.21)
include(${CMAKE_CURRENT_LIST_DIR}/helptext.cmake)

foreach(required PROGRAM OUTPUT)
    if(NOT DEFINED ${required})
        message(FATAL_ERROR "bashcompletion.cmake needs -D${required}=...")
    endif()
endforeach()
set(ENV{ASAN_OPTIONS} detect_leaks=0)

# Option names ("-h, --help" gives -h --help) and the value placeholder of a term.
function(split_term term names_var value_var)
    string(REPLACE "," "" term "${term}")
    string(REPLACE " " ";" words "${term}")
    set(names "")
    set(value "")
    foreach(word IN LISTS words)
        if(word MATCHES "^-")
            list(APPEND names "${word}")
        else()
            set(value "${word}")
        endif()
    endforeach()
    set(${names_var} "${names}" PARENT_SCOPE)
    set(${value_var} "${value}" PARENT_SCOPE)
endfunction()

gaitlab_run_help(help ${PROGRAM} --help)
gaitlab_help_items("${help}" "Commands" commands summaries)
gaitlab_help_items("${help}" "Options" global_terms global_texts)
if(NOT commands)
    message(FATAL_ERROR "no Commands section in '${PROGRAM} --help'")
endif()
set(top_words ${commands})
foreach(term IN LISTS global_terms)
    split_term("${term}" names value)
    list(APPEND top_words ${names})
endforeach()
list(JOIN top_words " " top_words)
list(JOIN commands "|" command_pattern)

set(cases "")
foreach(command IN LISTS commands)
    gaitlab_run_help(command_help ${PROGRAM} ${command} --help)
    gaitlab_help_items("${command_help}" "Options" terms texts)
    gaitlab_help_items("${command_help}" "Hyperparameters for --set KEY=VALUE" keys key_texts)
    set(options "")
    set(value_cases "")
    set(free_values "")
    list(LENGTH terms count)
    math(EXPR last "${count} - 1")
    foreach(index RANGE ${last})
        list(GET terms ${index} term)
        list(GET texts ${index} text)
        split_term("${term}" names value)
        list(APPEND options ${names})
        if(value STREQUAL "")
            continue()
        endif()
        list(JOIN names "|" pattern)
        if(value MATCHES "\\|")
            string(REPLACE "|" " " words "${value}")
            string(APPEND value_cases "            ${pattern}) _gaitlab_cli_words \"${words}\"; return ;;\n")
        elseif(value MATCHES "FILE")
            string(APPEND value_cases "            ${pattern}) _gaitlab_cli_files; return ;;\n")
        elseif(value STREQUAL "KEY=VALUE" AND keys)
            set(words "")
            foreach(key IN LISTS keys)
                list(APPEND words "${key}=")
            endforeach()
            list(JOIN words " " words)
            string(APPEND value_cases "            ${pattern}) _gaitlab_cli_words \"${words}\" nospace; return ;;\n")
        elseif(text MATCHES "([a-z]+(\\|[a-z]+)+)")
            string(REPLACE "|" " " words "${CMAKE_MATCH_1}")
            string(APPEND value_cases "            ${pattern}) _gaitlab_cli_words \"${words}\"; return ;;\n")
        else()
            list(APPEND free_values ${names})
        endif()
    endforeach()
    if(free_values)
        list(JOIN free_values "|" pattern)
        string(APPEND value_cases "            ${pattern}) return ;;\n")
    endif()
    list(JOIN options " " options)
    string(APPEND cases "    ${command})\n        case \$prev in\n${value_cases}        esac\n"
                        "        _gaitlab_cli_words \"${options}\"\n        ;;\n")
endforeach()

set(script "# bash completion for gaitlab-cli. Generated from its --help texts by
# resources/packaging/bashcompletion.cmake: do not edit.

_gaitlab_cli_words()
{
    [ \"\${2:-}\" = nospace ] && compopt -o nospace 2>/dev/null
    mapfile -t COMPREPLY < <(compgen -W \"\$1\" -- \"\$cur\")
}

_gaitlab_cli_files()
{
    compopt -o filenames 2>/dev/null
    mapfile -t COMPREPLY < <(compgen -f -- \"\$cur\")
}

_gaitlab_cli()
{
    local cur=\${COMP_WORDS[COMP_CWORD]} prev=\${COMP_WORDS[COMP_CWORD - 1]}
    local command='' i
    COMPREPLY=()
    [ \"\$prev\" = = ] && return # a --set value
    for ((i = 1; i < COMP_CWORD; i++)); do
        case \${COMP_WORDS[i]} in
        ${command_pattern})
            command=\${COMP_WORDS[i]}
            break
            ;;
        esac
    done
    case \$command in
    '')
        _gaitlab_cli_words \"${top_words}\"
        ;;
${cases}    esac
}

complete -F _gaitlab_cli gaitlab-cli
")
gaitlab_unprotect(script "${script}")
file(WRITE "${OUTPUT}.tmp" "${script}")
file(COPY_FILE "${OUTPUT}.tmp" "${OUTPUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUTPUT}.tmp")
