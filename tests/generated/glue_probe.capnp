# The glue probe: every type and shape capnpc-meshswap supports, in params and results, so
# that tests/generated can drive each through the Api, Stub, Skeleton and Counting layers.
@0x8f15fe42735f76d7;

using Cxx = import "/capnp/c++.capnp";
$Cxx.namespace("meshswap::probe");

using Base = import "glue_probe_base.capnp";

interface Counter {
  # A capability the server hands out (an interface result) or a client hands in (a param).

  add @0 (amount :Int64) -> (total :Int64);
  # Adds to the running total and returns the new total.

  push @1 (amount :Int64) -> stream;
  # Adds to the running total, unanswered (a streaming method). A negative amount fails it,
  # and every later call fails after it.
}

interface Probe extends(Base.Named) {
  # Echoes, computes and fails on demand. Extends an interface of another file. It receives no
  # capabilities, so its skeleton serves calls directly.

  echoScalars @0 (flag :Bool, i8 :Int8, i16 :Int16, i32 :Int32, i64 :Int64,
                  u8 :UInt8, u16 :UInt16, u32 :UInt32, u64 :UInt64,
                  f32 :Float32, f64 :Float64, color :Base.Color)
      -> (flag :Bool, i8 :Int8, i16 :Int16, i32 :Int32, i64 :Int64,
          u8 :UInt8, u16 :UInt16, u32 :UInt32, u64 :UInt64,
          f32 :Float32, f64 :Float64, color :Base.Color);
  # Every scalar type and an enum, returned unchanged (many results: out-parameters, renamed
  # "<name>Out" where a param has the same name).

  echoBlobs @1 (text :Text, bytes :Data) -> (text :Text, bytes :Data);
  # Text and Data, returned unchanged.

  echoLists @2 (i8s :List(Int8), i16s :List(Int16), i32s :List(Int32), i64s :List(Int64),
                u8s :List(UInt8), u16s :List(UInt16), u32s :List(UInt32), u64s :List(UInt64),
                f32s :List(Float32), f64s :List(Float64), colors :List(Base.Color))
      -> (i8s :List(Int8), i16s :List(Int16), i32s :List(Int32), i64s :List(Int64),
          u8s :List(UInt8), u16s :List(UInt16), u32s :List(UInt32), u64s :List(UInt64),
          f32s :List(Float32), f64s :List(Float64), colors :List(Base.Color));
  # A list of every number type and of an enum, returned unchanged.

  sum @3 (values :List(Float64)) -> (total :Float64);
  # The sum of the values, in order (a single scalar result: the return value).

  classify @4 (value :Int64) -> (color :Base.Color);
  # red below zero, green at zero, blue above (a single enum result: the return value).

  ping @5 () -> ();
  # Counts a call: no params, no results.

  fail @6 (code :Int32, message :Text) -> ();
  # Raises an ApiError with this code and message.

  failOther @7 (message :Text) -> ();
  # Raises a std::runtime_error with this message (arrives as code failure).

  openCounter @8 (start :Int64) -> (counter :Counter);
  # A new counter at `start` (a single interface result: the return value).

  openCounterPair @9 (start :Int64) -> (first :Counter, second :Counter);
  # Two independent new counters at `start` (interface results as out-parameters).

  openHub @10 () -> (hub :Hub);
  # The hub of this probe (an interface result whose skeleton is served on fibers).

  toggle @11 (default :Bool) -> (flipped :Bool);
  # The negation of `default` (a C++ keyword as a name: the param is spelled default_).

  scale @12 (values :List(Float64), factor :Float64) -> (scaled :List(Float64));
  # Each value times factor. Added to prove that a new method needs no hand-written glue:
  # nothing but this declaration (and the test's implementation of it) was written for it.
}

interface Hub {
  # Where capabilities come in: its skeleton serves calls on fibers, so that the implementation
  # can call them back.

  visit @0 (callback :Base.Callback, count :UInt32) -> (visited :UInt32);
  # Calls callback.onItem(i, i / 2) for i = 0, 1, ... count - 1 until it returns false; the
  # number of calls made (an interface param used as a callback).

  visitWeights @1 (callback :Base.Callback, weights :List(Float64))
      -> (accepted :List(UInt32), summary :Text);
  # Calls callback.onItem(i, weights[i]) for every weight; the indices it returned true for,
  # and "<accepted> of <weights>" (lists and Text through a fiber-served call).

  addAll @2 (counter :Counter, amounts :List(Int64)) -> (total :Int64);
  # Adds each amount to the caller's counter, in order; the counter's last total (a same-file
  # interface param, called back).

  relay @3 (callback :Base.Callback) -> (callback :Base.Callback);
  # The callback it was given, or none when none was (a capability passed back and returned).
}
