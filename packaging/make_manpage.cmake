# Generates a man page with help2man from a program's --help, then gzips it (Debian keeps
# man pages compressed). Run as a script:
#   cmake -DPROGRAM=path/to/cranelab -DHELP2MAN=... -DGZIP=... -DNAME="one-line summary"
#         -DINCLUDE_IN=packaging/cranelab.h2m -DOUT=build/.../cranelab.1
#         [-DSUBCOMMANDS=gui,simulate,run,params] [-DVERSION_STRING=0.1.0]
#         -P make_manpage.cmake
# Each SUBCOMMAND's `PROGRAM SUBCOMMAND --help` (ArgumentParser::usage(): "usage: ..."
# then one "  --flag VALUE<padding> help" line per option) becomes a section
# "OPTIONS OF <program> <subcommand>" with one .TP paragraph per option. The hand-written
# sections of INCLUDE_IN (description, environment, files, exit status, examples) are
# added by help2man's --include.
foreach(var PROGRAM HELP2MAN GZIP NAME INCLUDE_IN OUT)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "make_manpage.cmake: -D${var}=... is missing")
  endif()
endforeach()
get_filename_component(program_name ${PROGRAM} NAME)
string(REPLACE "," ";" SUBCOMMANDS "${SUBCOMMANDS}")

# Text to roff: backslashes escaped, a leading '.' or '\'' made literal.
function(roff_text out text)
  string(REPLACE "\\" "\\e" text "${text}")
  string(REGEX REPLACE "^([.'])" "\\\\&\\1" text "${text}")
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

# "--flag VALUE" to roff: bold flag with \- for its hyphens, italic value form.
function(roff_option out left)
  string(REGEX MATCH "^([^ ]+)( (.*))?$" _ "${left}")
  set(flag "${CMAKE_MATCH_1}")
  set(value "${CMAKE_MATCH_3}")
  string(REPLACE "-" "\\-" flag "${flag}")
  roff_text(value "${value}")
  if(value STREQUAL "")
    set(${out} "\\fB${flag}\\fR" PARENT_SCOPE)
  else()
    set(${out} "\\fB${flag}\\fR \\fI${value}\\fR" PARENT_SCOPE)
  endif()
endfunction()

set(include_text "")
foreach(command IN LISTS SUBCOMMANDS)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env QT_QPA_PLATFORM=offscreen
                          ${PROGRAM} ${command} --help
                  OUTPUT_VARIABLE help ERROR_VARIABLE err RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0 OR NOT help MATCHES "^usage: ")
    message(FATAL_ERROR "make_manpage.cmake: '${program_name} ${command} --help' exited ${rc} "
                        "without a usage text on stdout:\n${help}${err}")
  endif()
  # One list element per line; ';' and brackets kept out of CMake's list splitting.
  string(REPLACE ";" "@SEMI@" help "${help}")
  string(REPLACE "[" "@LB@" help "${help}")
  string(REPLACE "]" "@RB@" help "${help}")
  string(REPLACE "\n" ";" lines "${help}")
  set(section "[OPTIONS OF ${program_name} ${command}]\n")
  foreach(line IN LISTS lines)
    string(REPLACE "@SEMI@" ";" line "${line}")
    string(REPLACE "@LB@" "[" line "${line}")
    string(REPLACE "@RB@" "]" line "${line}")
    if(line STREQUAL "")
      continue()
    elseif(line MATCHES "^usage: (.*)$")
      roff_text(usage "${CMAKE_MATCH_1}")
      string(APPEND section ".B ${usage}\n.PP\n")
    elseif(line MATCHES "^  (-.*)$")
      # The option part is padded to 34 columns; a longer one is followed by one space.
      string(LENGTH "${line}" length)
      string(SUBSTRING "${line}" 0 34 left)
      if(length GREATER 35 AND left MATCHES " $")
        string(SUBSTRING "${line}" 35 -1 description)
      else()
        string(REGEX MATCH "^  ([^ ]+( [^ ]+)?) (.*)$" _ "${line}")
        set(left "${CMAKE_MATCH_1}")
        set(description "${CMAKE_MATCH_3}")
      endif()
      string(STRIP "${left}" left)
      roff_option(tag "${left}")
      roff_text(description "${description}")
      string(APPEND section ".TP\n${tag}\n${description}\n")
    else()
      string(STRIP "${line}" line)
      roff_text(line "${line}")
      string(APPEND section "${line}\n")
    endif()
  endforeach()
  string(APPEND include_text "${section}\n")
endforeach()
file(READ ${INCLUDE_IN} static_text)  # after the options: help2man keeps the include's order
string(APPEND include_text "${static_text}")

get_filename_component(out_dir ${OUT} DIRECTORY)
file(MAKE_DIRECTORY ${out_dir})
set(include_file ${OUT}.h2m)
file(WRITE ${include_file} "${include_text}")

# help2man takes its SYNOPSIS from a line "Usage: ..." (capital U); cranelab prints "usage:".
# help2man therefore runs a wrapper named like the program that only capitalises that word.
set(wrapper ${out_dir}/wrapper/${program_name})
file(WRITE ${wrapper}
     "#!/bin/sh\n"
     "out=$(QT_QPA_PLATFORM=offscreen '${PROGRAM}' \"$@\") || exit $?\n"
     "printf '%s\\n' \"$out\" | sed 's/^usage: /Usage: /'\n")
file(CHMOD ${wrapper} PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
     WORLD_READ WORLD_EXECUTE)

set(version_args)
if(NOT VERSION_STRING STREQUAL "")
  set(version_args --version-string=${VERSION_STRING})
endif()
execute_process(COMMAND ${HELP2MAN} --no-info --section=1 --name=${NAME}
                        --include=${include_file} ${version_args} --output=${OUT} ${wrapper}
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "make_manpage.cmake: help2man failed on ${PROGRAM} (${rc}):\n${err}")
endif()
# gzip -n: no name or time stamp in the archive, so the package is reproducible.
file(REMOVE ${OUT}.gz)
execute_process(COMMAND ${GZIP} -9 -n -k ${OUT} RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "make_manpage.cmake: gzip failed on ${OUT} (${rc}):\n${err}")
endif()
