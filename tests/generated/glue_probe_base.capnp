# The glue probe's imported half: an enum, a callback interface and a base interface that
# glue_probe.capnp uses across a file (and namespace) boundary.
@0xb1ea24ad9a07a994;

using Cxx = import "/capnp/c++.capnp";
$Cxx.namespace("meshswap::probe::base");

enum Color {
  # An enum crosses the glue as capnp's own C++ enum (::meshswap::probe::base::Color).
  red @0;
  # The first enumerant (capnp's zero default).
  green @1;
  # A middle one.
  blue @2;
  # The last one.
}

interface Callback {
  # A capability a client passes to Probe.visit; the server calls it back while it serves.

  onItem @0 (index :UInt32, weight :Float64) -> (keepGoing :Bool);
  # Told one item; returning false stops the visit.
}

interface Named {
  # A base interface: Probe extends it, so its method reaches Probe's stub, skeleton and counter.

  name @0 () -> (name :Text);
  # The object's name (a single Text result: an out-parameter, not a return value).
}
