// Placeholder translation unit until the builtin tables land.
namespace fishbone::stdlib {}
