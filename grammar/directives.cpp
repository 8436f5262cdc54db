#include "grammar/directives.hpp"

#include <string>
#include <string_view>

namespace featc::grammar {
namespace {

struct DirectiveWord {
  std::string_view word;
  std::string_view forms;  // how it is written, for messages
};

constexpr DirectiveWord kDirectiveWords[] = {
    {"plate", "'plate FEATURE;' or 'plate FEATURE drop DIMENSION;'"},
    {"beam", "'beam FEATURE;' or 'beam FEATURE along DIMENSION;'"},
    {"omit", "'omit FEATURE;'"},
    {"keep", "'keep FEATURE;'"},
    {"auto", "'auto ratio VALUE;'"},
    {"mesh", "'mesh size VALUE;', 'mesh nodes VALUE;', 'mesh size VALUE near F;' or 'mesh size VALUE on F.E;'"},
    {"material", "'material NAME(ARG = VALUE, ...);'"},
    {"use", "'use MATERIAL;' or 'use MATERIAL for FEATURE, ...;'"},
    {"fix", "'fix FEATURE.ENTITY;'"},
    {"load", "'load FEATURE.ENTITY pressure VALUE;' or 'load FEATURE.ENTITY force (X, Y, Z);'"},
};

const DirectiveWord* findDirectiveWord(std::string_view word) {
  for (const DirectiveWord& known : kDirectiveWords)
    if (known.word == word) return &known;
  return nullptr;
}

// A directive written in a shape its word does not take: reported at the word
// when the word is unknown, else at `where` with the forms the word takes.
void reportMisshapen(const Name& word, const SourceRange& where, Diagnostics& diagnostics) {
  const DirectiveWord* known = findDirectiveWord(word.text);
  if (!known) {
    diagnostics.error("unknown-directive", word.range,
                      "unknown analysis directive '" + word.text + "'");
    return;
  }
  diagnostics.error("malformed-directive", where,
                    "'" + word.text + "' is written " + std::string(known->forms));
}

// `expected` lists the modifiers the word takes, quoted: "'size' or 'nodes'".
void reportUnknownModifier(const Name& word, const Name& modifier, std::string_view expected,
                           Diagnostics& diagnostics) {
  diagnostics.error("unknown-modifier", modifier.range,
                    "unknown modifier '" + modifier.text + "' for '" + word.text + "'; expected " +
                        std::string(expected));
}

// plate F [drop DIM]; beam F [along DIM];
std::optional<Directive> makeAbstraction(const WordsShape& shape, Diagnostics& diagnostics) {
  bool plate = shape.word.text == "plate";
  std::string modifierWord = plate ? "drop" : "along";
  AbstractionDirective directive;
  directive.kind = plate ? AbstractionDirective::Kind::Plate : AbstractionDirective::Kind::Beam;
  directive.feature = shape.name;
  directive.range = shape.range;
  if (!shape.modifier) return directive;
  if (shape.modifier->text != modifierWord) {
    reportUnknownModifier(shape.word, *shape.modifier, "'" + modifierWord + "'", diagnostics);
    return std::nullopt;
  }
  if (shape.items.size() > 1) {
    diagnostics.error("malformed-directive", shape.items[1].range,
                      "'" + modifierWord + "' takes one dimension");
    return std::nullopt;
  }
  directive.dimension = shape.items.front();
  return directive;
}

// use MATERIAL [for F, G, ...];
std::optional<Directive> makeUse(const WordsShape& shape, Diagnostics& diagnostics) {
  if (shape.modifier && shape.modifier->text != "for") {
    reportUnknownModifier(shape.word, *shape.modifier, "'for'", diagnostics);
    return std::nullopt;
  }
  return UseDirective{shape.name, shape.items, shape.range};
}

}  // namespace

std::optional<Directive> makeDirective(const WordsShape& shape, Diagnostics& diagnostics) {
  const std::string& word = shape.word.text;
  if (word == "plate" || word == "beam") return makeAbstraction(shape, diagnostics);
  if (word == "use") return makeUse(shape, diagnostics);
  if ((word == "omit" || word == "keep") && !shape.modifier) {
    AbstractionDirective directive;
    directive.kind =
        word == "omit" ? AbstractionDirective::Kind::Omit : AbstractionDirective::Kind::Keep;
    directive.feature = shape.name;
    directive.range = shape.range;
    return directive;
  }
  reportMisshapen(shape.word, shape.modifier ? shape.modifier->range : shape.word.range,
                  diagnostics);
  return std::nullopt;
}

namespace {

// `mesh size EXPR near F;` or `mesh size EXPR on F.E;`.
std::optional<Directive> localSize(const ValueShape& shape, Diagnostics& diagnostics) {
  const Name& place = *shape.place;
  if (place.text == "near" && shape.placeName)
    return MeshDirective{MeshDirective::Kind::Size, shape.value, shape.range,
                         MeshDirective::Place{true, *shape.placeName, std::nullopt}};
  if (place.text == "on" && shape.placeRef)
    return MeshDirective{MeshDirective::Kind::Size, shape.value, shape.range,
                         MeshDirective::Place{false, shape.placeRef->feature, shape.placeRef->entity}};
  std::string expected = place.text == "near"  ? "'near' takes a feature: mesh size EXPR near F;"
                         : place.text == "on" ? "'on' takes a feature's face: mesh size EXPR on F.E;"
                                              : "a local mesh size is 'near F' or 'on F.E', not '" + place.text + "'";
  diagnostics.error("malformed-directive", place.range, expected);
  return std::nullopt;
}

}  // namespace

std::optional<Directive> makeDirective(const ValueShape& shape, Diagnostics& diagnostics) {
  const std::string& word = shape.word.text;
  const std::string& modifier = shape.modifier.text;
  if (shape.place && word != "mesh") {
    reportMisshapen(shape.word, shape.place->range, diagnostics);
    return std::nullopt;
  }
  if (word == "auto") {
    if (modifier == "ratio") return AutoRatioDirective{shape.value, shape.range};
    reportUnknownModifier(shape.word, shape.modifier, "'ratio'", diagnostics);
    return std::nullopt;
  }
  if (word == "mesh") {
    if (modifier == "size" && shape.place) return localSize(shape, diagnostics);
    if (modifier == "size")
      return MeshDirective{MeshDirective::Kind::Size, shape.value, shape.range, std::nullopt};
    if (modifier == "nodes" && shape.place) {
      diagnostics.error("malformed-directive", shape.place->range,
                        "'mesh nodes' is the whole mesh's: only 'mesh size' takes 'near F' or 'on F.E'");
      return std::nullopt;
    }
    if (modifier == "nodes")
      return MeshDirective{MeshDirective::Kind::Nodes, shape.value, shape.range, std::nullopt};
    reportUnknownModifier(shape.word, shape.modifier, "'size' or 'nodes'", diagnostics);
    return std::nullopt;
  }

  reportMisshapen(shape.word, shape.word.range, diagnostics);
  return std::nullopt;
}

std::optional<Directive> makeDirective(const ArgumentsShape& shape, Diagnostics& diagnostics) {
  if (shape.word.text == "material") return MaterialDirective{shape.name, shape.args, shape.range};
  reportMisshapen(shape.word, shape.word.range, diagnostics);
  return std::nullopt;
}

std::optional<Directive> makeDirective(const EntityShape& shape, Diagnostics& diagnostics) {
  const std::string& word = shape.word.text;
  if (word == "fix" && !shape.modifier) return FixDirective{shape.entity, shape.range};
  if (word != "load" || !shape.modifier) {
    reportMisshapen(shape.word, shape.modifier ? shape.modifier->range : shape.word.range,
                    diagnostics);
    return std::nullopt;
  }
  const Name& modifier = *shape.modifier;
  LoadDirective load;
  load.entity = shape.entity;
  load.range = shape.range;
  if (modifier.text == "pressure") {
    if (!shape.value) {
      diagnostics.error("malformed-directive", modifier.range,
                        "'pressure' takes one value, not (X, Y, Z)");
      return std::nullopt;
    }
    load.kind = LoadDirective::Kind::Pressure;
    load.pressure = shape.value;
    return load;
  }
  if (modifier.text == "force") {
    if (!shape.vector) {
      diagnostics.error("malformed-directive", modifier.range,
                        "'force' takes three values: (X, Y, Z)");
      return std::nullopt;
    }
    load.kind = LoadDirective::Kind::Force;
    load.force = *shape.vector;
    return load;
  }
  reportUnknownModifier(shape.word, modifier, "'pressure' or 'force'", diagnostics);
  return std::nullopt;
}

}  // namespace featc::grammar
