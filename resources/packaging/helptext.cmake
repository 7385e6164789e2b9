# Reading a program's --help text in CMake scripts (manpage.cmake, bashcompletion.cmake).
#
# The help texts of gaitlab and gaitlab-cli share one layout: a "usage:" line, paragraphs,
# and sections headed "Name:" (unindented) whose items are "  TERM  TEXT" lines (two spaces,
# the term, at least two spaces, the text) continued by lines indented four or more spaces.

# Runs PROGRAM ARGS... and returns its standard output; a failing run stops the script.
function(gaitlab_run_help out)
    execute_process(COMMAND ${ARGN} OUTPUT_VARIABLE text ERROR_VARIABLE errors
                    RESULT_VARIABLE status)
    if(NOT status EQUAL 0 OR text STREQUAL "")
        message(FATAL_ERROR "'${ARGN}' failed (${status}): ${errors}")
    endif()
    set(${out} "${text}" PARENT_SCOPE)
endfunction()

# Splits text into a list of lines. ; [ and ] would confuse CMake lists and are replaced by
# the markers <semicolon>, <lbracket>, <rbracket>; gaitlab_unprotect puts them back.
function(gaitlab_help_lines out text)
    string(REPLACE ";" "<semicolon>" text "${text}")
    string(REPLACE "[" "<lbracket>" text "${text}")
    string(REPLACE "]" "<rbracket>" text "${text}")
    string(REGEX REPLACE "\n$" "" text "${text}")
    string(REPLACE "\n" ";" lines "${text}")
    set(${out} "${lines}" PARENT_SCOPE)
endfunction()

function(gaitlab_unprotect out text)
    string(REPLACE "<semicolon>" ";" text "${text}")
    string(REPLACE "<lbracket>" "[" text "${text}")
    string(REPLACE "<rbracket>" "]" text "${text}")
    set(${out} "${text}" PARENT_SCOPE)
endfunction()

# The items of one section: their terms in <terms> and their texts (continuations joined,
# still protected) in <texts>, index for index.
function(gaitlab_help_items text section terms texts)
    gaitlab_help_lines(lines "${text}")
    set(current "")
    set(found_terms "")
    set(found_texts "")
    set(item_text "")
    set(in_item FALSE)
    foreach(line IN LISTS lines)
        if(line MATCHES "^([A-Za-z][^:]*):$")
            set(current "${CMAKE_MATCH_1}")
        elseif(current STREQUAL section AND line MATCHES "^  ([^ ]+( [^ ]+)*)   *(.*)$")
            if(in_item)
                list(APPEND found_texts "${item_text}")
            endif()
            list(APPEND found_terms "${CMAKE_MATCH_1}")
            set(item_text "${CMAKE_MATCH_3}")
            set(in_item TRUE)
        elseif(in_item AND line MATCHES "^    +(.*)$")
            string(APPEND item_text " ${CMAKE_MATCH_1}")
        elseif(in_item)
            list(APPEND found_texts "${item_text}")
            set(in_item FALSE)
        endif()
    endforeach()
    if(in_item)
        list(APPEND found_texts "${item_text}")
    endif()
    set(${terms} "${found_terms}" PARENT_SCOPE)
    set(${texts} "${found_texts}" PARENT_SCOPE)
endfunction()
