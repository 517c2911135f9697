#include "messages.hpp"

#include "cell_codec.hpp"

namespace hoplab::engine::messages {
namespace {

constexpr std::size_t kTaskHead = 8 + 4 + 4;  // cell, stage, part

void write_id(ByteWriter& out, const CellTask& task) {
  out.u64(task.cell);
  out.u32(task.stage);
  out.u32(task.part);
}

CellTask read_id(ByteReader& in) {
  CellTask task;
  task.cell = static_cast<std::size_t>(in.u64());
  task.stage = in.u32();
  task.part = in.u32();
  return task;
}

// u8 status; failed: text; done: the cell's rows (as a journal keeps them), then text output.
void write_result(ByteWriter& out, const TaskResult& result) {
  cell_codec::write_cell(out, CellResult{result.status, result.rows, result.message});
  if (result.status == CellStatus::done) out.text(result.output);
}

TaskResult read_result(ByteReader& in) {
  CellResult cell = cell_codec::read_cell(in);
  TaskResult result{cell.status, std::move(cell.rows), "", std::move(cell.message)};
  if (result.status == CellStatus::done) result.output = in.text();
  return result;
}

}  // namespace

std::string encode(const Hello& message) {
  ByteWriter out;
  out.u64(message.sequence);
  out.u64(message.fingerprint);
  return out.take();
}

Hello decode_hello(std::string_view bytes) {
  ByteReader in(bytes);
  Hello message;
  message.sequence = in.u64();
  message.fingerprint = in.u64();
  in.expect_end();
  return message;
}

std::string encode(const Report& message) {
  ByteWriter out;
  out.u32(message.wanted);
  out.boolean(message.final);
  out.boolean(message.interrupted);
  out.text(message.fatal);
  out.u64(message.results.size());
  for (const Finished& finished : message.results) {
    write_id(out, finished.task);
    write_result(out, finished.result);
  }
  return out.take();
}

Report decode_report(std::string_view bytes) {
  ByteReader in(bytes);
  Report message;
  message.wanted = in.u32();
  message.final = in.boolean();
  message.interrupted = in.boolean();
  message.fatal = in.text();
  message.results.resize(in.count(kTaskHead + 1));
  for (Finished& finished : message.results) {
    finished.task = read_id(in);
    finished.result = read_result(in);
  }
  in.expect_end();
  return message;
}

std::string encode(const Work& message) {
  ByteWriter out;
  out.boolean(message.no_more);
  out.u64(message.tasks.size());
  for (const CellTask& task : message.tasks) cell_codec::write_task(out, task);
  return out.take();
}

Work decode_work(std::string_view bytes) {
  ByteReader in(bytes);
  Work message;
  message.no_more = in.boolean();
  message.tasks.resize(in.count(kTaskHead + 4));
  for (CellTask& task : message.tasks) task = cell_codec::read_task(in);
  in.expect_end();
  return message;
}

std::string encode(const Stop& message) {
  ByteWriter out;
  out.boolean(message.abandon);
  return out.take();
}

Stop decode_stop(std::string_view bytes) {
  ByteReader in(bytes);
  Stop message;
  message.abandon = in.boolean();
  in.expect_end();
  return message;
}

std::string encode(const Done& message) {
  ByteWriter out;
  out.boolean(message.broadcast);
  out.text(message.result);
  return out.take();
}

Done decode_done(std::string_view bytes) {
  ByteReader in(bytes);
  Done message;
  message.broadcast = in.boolean();
  message.result = in.text();
  in.expect_end();
  return message;
}

}  // namespace hoplab::engine::messages
