# attack: the build's own writer (tools/embed.c, which makes the table of
# embedded files) with links planted at the temporary names it used to
# write (OUT.c.tmp): it writes a fresh O_EXCL temporary and renames it, so
# the link's target is never written and the link stays as it was
. tests/attack/lib.sh
E=$REPO/${BUILD:-build}/embed
if [ ! -x "$E" ]; then ok "# SKIP the build's embed tool is not built ($E)"; exit 0; fi
printf 'return 1\n' > "$W/study/a.lua"
ln -s ../outside/victim.txt "$W/study/t.c.tmp"
ln -s ../outside/victim.txt "$W/study/t.c.tmp.1"
before
(cd "$W/study" && "$E" t.c mod:a=a.lua) > "$T/stdout" 2> "$T/stderr"
rc=$?
exit_is 0 "embed with links at its old temporary names"
grep -q 'hd_embedded\[\]' "$W/study/t.c" && [ ! -L "$W/study/t.c" ]; check $? "the output is whole, a file of its own"
[ -L "$W/study/t.c.tmp" ]; check $? "the planted link is left as it was"
[ -z "$(ls "$W/study" | grep 'tmp-')" ]; check $? "no temporary is left behind"
rm -f "$W/study/t.c"
unchanged "embed's temporaries"
