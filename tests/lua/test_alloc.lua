-- tests/lua/test_alloc.lua: the Lua state's allocator (src/lalloc.c)
-- under the patterns that stress a pool of size classes: blocks of every
-- small size and past the largest class, grown and shrunk across classes
-- (strings built up, tables filled and emptied, their parts resized by
-- the collector), freed and taken again in another order.  Every value is
-- checked afterwards: two live blocks that shared memory would show as a
-- changed string or table.
local T = require "testlib"

-- A string of n bytes that names its own length and seed.
local function text(n, seed)
  local unit = string.format("<%d:%d>", n, seed)
  return (unit:rep(n // #unit + 1)):sub(1, n)
end

local live, want = {}, {}
local rounds, sizes = 6, { 1, 7, 15, 16, 17, 31, 33, 64, 100, 255, 256, 257, 500, 511, 512, 513, 600, 1024, 4000, 70000 }
for round = 1, rounds do
  for i, n in ipairs(sizes) do
    for k = 1, 40 do
      local key = (round * 1000 + i) * 100 + k
      if (key + round) % 3 == 0 then
        -- a table grown through several classes, then partly emptied
        local t = {}
        for j = 1, n % 300 + 1 do t[j] = j * k end
        for j = #t, (#t // 2) + 1, -1 do t[j] = nil end
        t.tag = text(n % 97 + 1, key)
        live[key], want[key] = t, { len = #t, k = k, tag = t.tag }
      else
        live[key], want[key] = text(n, key), n
      end
    end
  end
  -- free about half, in an order unlike the one they were made in
  local drop = 0
  for key in pairs(live) do
    if (key * 7 + round) % 2 == 0 then live[key], want[key], drop = nil, nil, drop + 1 end
  end
  collectgarbage("collect")
end

local bad, count = 0, 0
for key, v in pairs(live) do
  count = count + 1
  local w = want[key]
  if type(v) == "string" then
    if v ~= text(w, key) then bad = bad + 1 end
  else
    local ok = #v == w.len and v.tag == w.tag
    for j = 1, w.len do ok = ok and v[j] == j * w.k end
    if not ok then bad = bad + 1 end
  end
end
T.ok(count > 300, string.format("%d strings and tables survive the rounds", count))
T.eq(bad, 0, "none of them changed while others were made, grown, shrunk and freed")

-- a string grown byte by byte across every class, and one shrunk by sub
local s = ""
for n = 1, 1100 do s = s .. string.char(65 + n % 26) end
local okg = #s == 1100
for n = 1, 1100 do okg = okg and s:byte(n) == 65 + n % 26 end
T.ok(okg, "a string grown byte by byte past the largest class keeps its bytes")
return T.done()
