-- src/lua/status.lua (hd.status): the Lua face of the one status scheme
-- (include/humpdyn/status.h).  Errors a user causes are raised here:
--   die(fmt, ...)              bad input: a plain message (the caller's
--                              file:line is added where a study called)
--   raise(status, fmt, ...)    an error with a status: {status=, message=}
--   interrupted(sig, fmt, ...) stopped by signal sig
--   check_fields(t, known, what) a field t should not have: die
-- src/main.c alone turns a status into the process's exit status; a
-- command returns a status too (M.OK, M.FAILED, ...).

local sim = require "hd.sim"
local guard = require "hd.guard"

local M = {}

-- the codes: M.OK, M.FAILED, M.INPUT, M.NUMERIC, M.NOMEM, M.INTR, ...
for name, code in pairs(sim.status) do M[name] = code end

M.strerror = sim.strerror

function M.die(fmt, ...) error(string.format(fmt, ...), 0) end

-- Refuse a field of table t that set `known` (name -> true) lacks, naming
-- the word (what, e.g. "cases{}") and the fields it takes: a misspelt
-- field is a mistake, never silently ignored.
function M.check_fields(t, known, what)
  for k in pairs(t) do
    if not known[k] then
      local names = {}
      for name in pairs(known) do names[#names + 1] = name end
      table.sort(names)
      M.die("%s: unknown field '%s' (the fields: %s)", what, tostring(k), table.concat(names, ", "))
    end
  end
end

-- Errors with a status are host errors (hd.guard.error): only humpdyn
-- makes them, so the exit status a script can cause is bad input, always.
function M.raise(status, fmt, ...)
  error(guard.error(status, string.format(fmt, ...)), 0)
end

function M.interrupted(sig, fmt, ...)
  error(guard.error(M.INTR, string.format(fmt, ...), sig), 0)
end

-- Bad input that even a shard must stop on (it is no placeholder's
-- doing): a host error with fatal = true.
function M.fatal(fmt, ...)
  local e = guard.error(M.INPUT, string.format(fmt, ...))
  e.fatal = true
  error(e, 0)
end

function M.is_fatal(err)
  return guard.is_error(err) and rawget(err, "fatal") == true
end

-- Is err the error of an interruption (SIGINT, SIGTERM)?
function M.is_interrupt(err)
  return guard.is_error(err) and rawget(err, "status") == M.INTR
end

-- The text of any error value, found without running code of its own
-- (a user's table with metamethods is read raw: hd.guard.normalize).
function M.message_of(err)
  local e = guard.normalize(err)
  if type(e) == "string" then return e end
  return rawget(e, "message")
end

return M
