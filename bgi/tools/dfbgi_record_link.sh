#!/bin/sh
# Records how CMake links a program with the bgi library (the working directory, then the
# command, one argument a line) for dfbgi, then runs the command. Used as the RULE_LAUNCH_LINK
# of dfbgi_link_probe: the first argument is the record to write.
record=$1
shift
{
    pwd
    printf '%s\n' "$@"
} >"$record.tmp" && mv "$record.tmp" "$record"
exec "$@"
