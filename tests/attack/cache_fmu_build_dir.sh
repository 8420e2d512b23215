# attack: links planted in the model cache at the FMU's old build
# directory names (fmu-build-PID, for the next few hundred process ids),
# pointing at a directory outside: the FMU is compiled in a fresh private
# directory of the cache (mkdtemp-style, 0700), so nothing is written
# through them and they stay as they were
. tests/attack/lib.sh
mkdir -p "$W/cache/humpdyn" "$W/outside/dir"
chmod 700 "$W/cache/humpdyn"
p=$(sh -c 'echo $$')
i=1
while [ $i -le 400 ]; do ln -s ../../outside/dir "$W/cache/humpdyn/fmu-build-$((p + i))"; i=$((i + 1)); done
before
LIMIT=120 hd fmu quarter_car -o out/q.fmu
exit_is 0 "fmu with links at the old build directory names"
[ -s "$W/out/q.fmu" ]; check $? "the FMU is written"
[ -z "$(ls -A "$W/outside/dir")" ]; check $? "nothing was written through a planted link"
[ -z "$(ls -A "$W/cache/humpdyn" | grep -v '^fmu-build-[0-9]*$' | grep -i 'fmu')" ]; check $? "no build directory is left in the cache"
unchanged "fmu build directory"
clean "fmu build directory"
