// docs/solids/scenario.md carries the tables of the declared numeric [[solid]] / [[contact]]
// keys exactly as the reader's declarations print them (regenerate: copy the text this test
// prints on failure between the markers).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "io/scenario_solids.hpp"
#include "solids/materials/material.hpp"
#include "support/scenario.hpp"

TEST(SolidsScenarioDocs, DeclarationTablesAreInTheDocs) {
  std::ifstream in(necksim::test::sourceDir() + "/docs/solids/scenario.md");
  ASSERT_TRUE(in.good());
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string doc = ss.str();
  const std::string begin = "<!-- solidsScenarioDocs() begin -->\n",
                    end = "<!-- solidsScenarioDocs() end -->";
  const size_t b = doc.find(begin), e = doc.find(end);
  ASSERT_NE(b, std::string::npos);
  ASSERT_NE(e, std::string::npos);
  const std::string in_doc = doc.substr(b + begin.size(), e - b - begin.size());
  const std::string generated = necksim::io::solidsScenarioDocs() + "\n";
  EXPECT_EQ(in_doc, generated) << "generated tables:\n" << generated;
}

// docs/solids/README.md carries the material parameter tables exactly as materialParameterDocs()
// prints them (regenerate: copy the tables this test prints on failure).
TEST(SolidsScenarioDocs, MaterialParameterTablesAreInTheReadme) {
  std::ifstream in(necksim::test::sourceDir() + "/docs/solids/README.md");
  ASSERT_TRUE(in.good());
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string doc = ss.str();
  using necksim::solids::MaterialKind;
  for (auto k : {MaterialKind::Elastic, MaterialKind::NeoHookean, MaterialKind::MooneyRivlin,
                 MaterialKind::FibreAnnulus, MaterialKind::HillFoam}) {
    const std::string table = necksim::solids::materialParameterDocs(k);
    EXPECT_NE(doc.find(table), std::string::npos) << "generated table:\n" << table;
  }
}
