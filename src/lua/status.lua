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

function M.raise(status, fmt, ...)
  error({ status = status, message = string.format(fmt, ...) }, 0)
end

function M.interrupted(sig, fmt, ...)
  error({ status = M.INTR, signal = sig, message = string.format(fmt, ...) }, 0)
end

-- Is err the error of an interruption (SIGINT, SIGTERM)?
function M.is_interrupt(err)
  return type(err) == "table" and err.status == M.INTR
end

return M
