#include "core/project/montecarlo_section.hpp"

#include "core/base/error.hpp"
#include "core/base/json_reader.hpp"

namespace waymark::project {

std::string_view to_string(Guarantee g) { return g == Guarantee::run ? "run" : "steps"; }

Guarantee guarantee_from_string(std::string_view text) {
  if (text == "steps") return Guarantee::steps;
  if (text == "run") return Guarantee::run;
  throw Error("guarantee: expected \"steps\" (p_MC) or \"run\" (p_run), got \"" + std::string(text) + "\"");
}

void validate(const MonteCarloSettings& s) {
  if (s.episodes < 1 || s.episodes > max_episodes)
    throw Error("montecarlo: episodes must be in 1.." + std::to_string(max_episodes) + ", got " +
                std::to_string(s.episodes));
  if (s.threads < 0) throw Error("montecarlo: threads must be >= 0 (0: all cores)");
  if (s.batch < 0) throw Error("montecarlo: batch must be >= 0 (0: automatic)");
}

MonteCarloSettings read_montecarlo_settings(const nlohmann::json& section, const std::string& source,
                                            std::vector<std::string>* warnings) {
  return read_montecarlo_section(section, source, warnings).settings;
}

MonteCarloSection read_montecarlo_section(const nlohmann::json& section, const std::string& source,
                                          std::vector<std::string>* warnings) {
  MonteCarloSection out;
  MonteCarloSettings& s = out.settings;
  base::JsonReader r(section, source, "/montecarlo", warnings);
  r.expect_object();
  auto count = [&](const char* key, long long lo, long long hi) -> long long {
    auto v = r.at(key);
    if (!v.value().is_number_integer()) v.fail("expected an integer");
    const long long n = v.value().get<long long>();
    if (n < lo || n > hi) v.fail("expected an integer in " + std::to_string(lo) + ".." + std::to_string(hi));
    return n;
  };
  if (r.has("episodes")) {
    out.episodes_given = true;
    if (r.at("episodes").value() == "auto") {
      s.until_decided = true;
      s.episodes = r.has("max_episodes") ? count("max_episodes", 1, max_episodes) : default_max_episodes;
    } else {
      s.episodes = count("episodes", 1, max_episodes);
    }
  }
  if (r.has("threads")) s.threads = static_cast<int>(count("threads", 0, 4096));
  if (r.has("batch")) s.batch = static_cast<int>(count("batch", 0, 1'000'000'000));
  if (r.has("seed")) {
    auto v = r.at("seed");
    const auto& j = v.value();
    if (j.is_number_unsigned())
      s.seed = j.get<std::uint64_t>();
    else if (j.is_number_integer() && j.get<long long>() >= 0)
      s.seed = static_cast<std::uint64_t>(j.get<long long>());
    else
      v.fail("expected an integer >= 0");
  }
  if (r.has("guarantee")) {
    auto v = r.at("guarantee");
    if (!v.value().is_string()) v.fail("expected \"steps\" or \"run\"");
    const std::string g = v.value().get<std::string>();
    if (g != "steps" && g != "run") v.fail("expected \"steps\" (p_MC) or \"run\" (p_run), got \"" + g + "\"");
    s.guarantee = guarantee_from_string(g);
  }
  if (r.has("control_variate")) {
    auto v = r.at("control_variate");
    if (!v.value().is_boolean()) v.fail("expected true or false");
    s.control_variate = v.value().get<bool>();
  }
  out.extra = r.unread();
  out.recorded = read_montecarlo_summary(out.extra);
  return out;
}

nlohmann::json montecarlo_settings_json(const MonteCarloSettings& s) {
  nlohmann::json j = {{"episodes", s.episodes}, {"seed", s.seed}, {"threads", s.threads}, {"batch", s.batch}};
  if (s.until_decided) j["episodes"] = "auto", j["max_episodes"] = s.episodes;
  if (s.guarantee == Guarantee::run) j["guarantee"] = "run";
  if (!s.control_variate) j["control_variate"] = false;
  return j;
}

nlohmann::json montecarlo_section_json(const MonteCarloSection& s) {
  nlohmann::json j = s.extra;
  j.update(montecarlo_settings_json(s.settings));
  return j;
}

MonteCarloSettings episode_settings(const std::optional<MonteCarloSection>& section, EpisodeChoice asked,
                                    EpisodeChoice fallback, std::optional<std::int64_t> max_episodes) {
  MonteCarloSettings s = section ? section->settings : MonteCarloSettings{};
  const EpisodeChoice choice =
      asked.kind != EpisodeChoice::Kind::project ? asked : section && section->episodes_given ? asked : fallback;
  switch (choice.kind) {
    case EpisodeChoice::Kind::automatic:
      s.until_decided = true;
      s.episodes = max_episodes.value_or(default_max_episodes);
      break;
    case EpisodeChoice::Kind::count:
      s.until_decided = false;
      s.episodes = choice.count;
      break;
    case EpisodeChoice::Kind::project: break;
  }
  if (max_episodes && s.until_decided) s.episodes = *max_episodes;
  return s;
}

}  // namespace waymark::project
